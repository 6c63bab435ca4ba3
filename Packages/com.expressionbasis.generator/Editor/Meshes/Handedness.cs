using ExpressionBasis.Geometry;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// OBJ files are right-handed, Unity is left-handed. Unity's own OBJ import mirrors x and
    /// reverses each triangle's winding; doing the same keeps our meshes facing the way the
    /// user's imported OBJ does. Mirroring twice is the identity, so both directions are one rule.
    /// </summary>
    public static class Handedness
    {
        public static Vector3 ToUnity(Vec3 v) => new Vector3((float)-v.X, (float)v.Y, (float)v.Z);

        public static Vec3 ToCore(Vector3 v) => new Vec3(-(double)v.x, v.y, v.z);

        /// <summary>Swaps the last two corners of every triangle (in place).</summary>
        public static void ReverseWinding(int[] triangles)
        {
            for (int t = 0; t + 2 < triangles.Length; t += 3)
            {
                int b = triangles[t + 1];
                triangles[t + 1] = triangles[t + 2];
                triangles[t + 2] = b;
            }
        }
    }
}
