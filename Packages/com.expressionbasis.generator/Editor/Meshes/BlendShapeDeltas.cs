using System.Collections.Generic;
using ExpressionBasis.Geometry;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Blendshape frames as Unity wants them: per Unity vertex, the difference from the neutral,
    /// in Unity's handedness. Positions (not vertices) carry the expression, so each copy of a
    /// position gets that position's delta; delta normals are recomputed from the shape's own
    /// geometry so that lighting follows the expression.
    /// </summary>
    public static class BlendShapeDeltas
    {
        public static Vector3[] Positions(int[] vertexToPosition, IReadOnlyList<Vec3> neutral, IReadOnlyList<Vec3> shape)
        {
            var d = new Vector3[vertexToPosition.Length];
            for (int v = 0; v < d.Length; v++)
            {
                int p = vertexToPosition[v];
                d[v] = Handedness.ToUnity(shape[p] - neutral[p]);
            }
            return d;
        }

        /// <param name="neutralNormals">Per-position normals of the neutral (<see cref="MeshAdjacency.VertexNormals"/>, over positions, so every copy of a position along a seam gets the same normal change), computed once for all shapes.</param>
        /// <param name="triangles">Triangles over positions, in the core's (OBJ) handedness.</param>
        public static Vector3[] Normals(int[] vertexToPosition, Vec3[] neutralNormals, Vec3[] shape, int[] triangles)
        {
            var shapeNormals = MeshAdjacency.VertexNormals(shape, triangles);
            var d = new Vector3[vertexToPosition.Length];
            for (int v = 0; v < d.Length; v++)
            {
                int p = vertexToPosition[v];
                d[v] = Handedness.ToUnity(shapeNormals[p] - neutralNormals[p]);
            }
            return d;
        }
    }
}
