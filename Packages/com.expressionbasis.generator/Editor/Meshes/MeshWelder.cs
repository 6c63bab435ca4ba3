using System.Collections.Generic;
using ExpressionBasis.Geometry;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>A Unity mesh welded by position for the math: seam copies become one vertex.</summary>
    public sealed class WeldedMesh
    {
        /// <summary>Distinct positions, in the core's (OBJ) handedness.</summary>
        public Vec3[] Positions { get; set; }
        /// <summary>Triangles over positions, winding in the core's handedness.</summary>
        public int[] Triangles { get; set; }
        /// <summary>The Unity mesh's vertices (split at seams) mapped to positions.</summary>
        public UnityMeshLayout Layout { get; set; }
    }

    public static class MeshWelder
    {
        /// <summary>Welds a Unity mesh (all submeshes) read on the main thread.</summary>
        public static WeldedMesh Weld(Mesh mesh)
        {
            var normals = mesh.normals;
            var uv = mesh.uv;
            var layout = new UnityMeshLayout
            {
                Vertices = mesh.vertices,
                Normals = normals.Length > 0 ? normals : null,
                Uv = uv.Length > 0 ? uv : null,
            };
            for (int s = 0; s < mesh.subMeshCount; s++)
            {
                layout.SubMeshes.Add(mesh.GetTriangles(s));
                layout.SubMeshMaterials.Add(null);
            }
            return Weld(layout);
        }

        /// <summary>
        /// Copies are found by exact position: Unity's importers duplicate a vertex at a seam
        /// with the very same float position, and a tolerance could merge distinct vertices
        /// such as closed lips.
        /// </summary>
        public static WeldedMesh Weld(UnityMeshLayout layout)
        {
            var index = new Dictionary<Vector3, int>();
            var positions = new List<Vec3>();
            var map = new int[layout.VertexCount];
            for (int v = 0; v < map.Length; v++)
            {
                var x = layout.Vertices[v];
                x = new Vector3(x.x + 0f, x.y + 0f, x.z + 0f); // −0 and +0 are one position
                if (!index.TryGetValue(x, out int p))
                {
                    p = positions.Count;
                    index.Add(x, p);
                    positions.Add(Handedness.ToCore(x));
                }
                map[v] = p;
            }
            var triangles = new List<int>();
            foreach (var sub in layout.SubMeshes)
                foreach (int v in sub) triangles.Add(map[v]);
            var t = triangles.ToArray();
            Handedness.ReverseWinding(t);
            layout.VertexToPosition = map;
            layout.PositionCount = positions.Count;
            return new WeldedMesh { Positions = positions.ToArray(), Triangles = t, Layout = layout };
        }
    }
}
