using System.Text;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Unity.Tests
{
    /// <summary>Small OBJ meshes written out as text, so tests read them with the real reader.</summary>
    static class TestMeshes
    {
        /// <summary>A unit cube centred at the origin, 6 quads, outward winding (right-handed),
        /// with a cross unwrap (14 UVs) and one normal per face (6 normals).</summary>
        public static string CubeObj(bool withUv, bool withNormals)
        {
            var sb = new StringBuilder();
            sb.Append("v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv -0.5 0.5 0.5\nv 0.5 0.5 0.5\n");
            sb.Append("v -0.5 0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\n");
            // Cross layout: 14 distinct UVs for 8 corners, the classic cube unwrap.
            sb.Append("vt 0.375 0\nvt 0.625 0\nvt 0.375 0.25\nvt 0.625 0.25\nvt 0.375 0.5\nvt 0.625 0.5\nvt 0.375 0.75\n");
            sb.Append("vt 0.625 0.75\nvt 0.375 1\nvt 0.625 1\nvt 0.875 0\nvt 0.875 0.25\nvt 0.125 0\nvt 0.125 0.25\n");
            sb.Append("vn 0 0 1\nvn 0 1 0\nvn 0 0 -1\nvn 0 -1 0\nvn 1 0 0\nvn -1 0 0\n");
            int[][] faces =
            {
                new[] { 1, 2, 4, 3 }, new[] { 3, 4, 6, 5 }, new[] { 5, 6, 8, 7 },
                new[] { 7, 8, 2, 1 }, new[] { 2, 8, 6, 4 }, new[] { 7, 1, 3, 5 },
            };
            int[][] uvs =
            {
                new[] { 1, 2, 4, 3 }, new[] { 3, 4, 6, 5 }, new[] { 5, 6, 8, 7 },
                new[] { 7, 8, 10, 9 }, new[] { 2, 11, 12, 4 }, new[] { 13, 1, 3, 14 },
            };
            for (int f = 0; f < 6; f++)
            {
                sb.Append('f');
                for (int k = 0; k < 4; k++)
                {
                    sb.Append(' ').Append(faces[f][k]);
                    if (withUv || withNormals) sb.Append('/');
                    if (withUv) sb.Append(uvs[f][k]);
                    if (withNormals) sb.Append('/').Append(f + 1);
                }
                sb.Append('\n');
            }
            return sb.ToString();
        }

        public static ObjMesh Cube(bool withUv, bool withNormals) =>
            ObjMesh.Parse(CubeObj(withUv, withNormals), "cube.obj");

        /// <summary>A (n+1)×(n+1) grid of quads in the z = 0 plane, facing +z.</summary>
        public static ObjMesh Grid(int n)
        {
            var sb = new StringBuilder();
            for (int j = 0; j <= n; j++)
                for (int i = 0; i <= n; i++)
                    sb.Append("v ").Append(i).Append(' ').Append(j).Append(" 0\n");
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    int a = j * (n + 1) + i + 1;
                    sb.Append("f ").Append(a).Append(' ').Append(a + 1).Append(' ').Append(a + n + 2).Append(' ').Append(a + n + 1).Append('\n');
                }
            return ObjMesh.Parse(sb.ToString(), "grid.obj", keepLayout: false);
        }
    }
}
