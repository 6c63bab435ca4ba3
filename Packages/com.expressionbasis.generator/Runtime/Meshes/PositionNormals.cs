using ExpressionBasis.Geometry;

namespace ExpressionBasis.Unity
{
    /// <summary>Area-weighted vertex normals over positions (not Unity vertices), so that every
    /// copy of a position along a seam gets the same normal change.</summary>
    public static class PositionNormals
    {
        public static Vec3[] Compute(Vec3[] positions, int[] triangles)
        {
            var n = new Vec3[positions.Length];
            for (int t = 0; t + 2 < triangles.Length; t += 3)
            {
                int a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
                var f = Vec3.Cross(positions[b] - positions[a], positions[c] - positions[a]);
                n[a] += f; n[b] += f; n[c] += f;
            }
            for (int i = 0; i < n.Length; i++) n[i] = n[i].Normalized();
            return n;
        }
    }
}
