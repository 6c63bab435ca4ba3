using System.Collections.Generic;
using ExpressionBasis.Meshes;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Splits an OBJ mesh into Unity vertices: one per distinct (position, UV, normal) corner, so
    /// positions are duplicated only along UV and normal seams. Each face is fanned exactly as
    /// the core fans it (corners a, k, k+1, here with the winding reversed), but faces are grouped
    /// into one submesh per material in order of first use, so the submeshes' triangles taken in
    /// order are the core's triangles only when the file uses one material (or its faces are
    /// already sorted by material). Nothing relies on that order: blendshape deltas go through
    /// <see cref="UnityMeshLayout.VertexToPosition"/>, and the math uses the core's own triangles.
    /// </summary>
    public static class ObjToUnityLayout
    {
        public static UnityMeshLayout Build(ObjMesh obj)
        {
            bool hasUv = obj.TexCoords.Length > 0;
            bool hasNormals = obj.Normals.Length > 0;
            var corners = new Dictionary<(int p, int t, int n), int>();
            var vertices = new List<Vector3>();
            var normals = new List<Vector3>();
            var uvs = new List<Vector2>();
            var map = new List<int>();
            var groups = new Dictionary<int, List<int>>();
            var layout = new UnityMeshLayout { PositionCount = obj.VertexCount };

            int VertexOf(int corner)
            {
                int p = obj.CornerPosition[corner];
                int t = hasUv ? obj.CornerTexCoord[corner] : -1;
                int n = hasNormals ? obj.CornerNormal[corner] : -1;
                if (corners.TryGetValue((p, t, n), out int v)) return v;
                v = vertices.Count;
                corners.Add((p, t, n), v);
                vertices.Add(Handedness.ToUnity(obj.Positions[p]));
                map.Add(p);
                if (hasUv) uvs.Add(t >= 0 ? new Vector2((float)obj.TexCoords[2 * t], (float)obj.TexCoords[2 * t + 1]) : Vector2.zero);
                if (hasNormals) normals.Add(n >= 0 ? Handedness.ToUnity(obj.Normals[n]).normalized : Vector3.zero);
                return v;
            }

            for (int f = 0; f < obj.FaceCount; f++)
            {
                int material = obj.FaceMaterial.Length > f ? obj.FaceMaterial[f] : -1;
                if (!groups.TryGetValue(material, out var tris))
                {
                    tris = new List<int>();
                    groups.Add(material, tris);
                    layout.SubMeshMaterials.Add(material >= 0 ? obj.Materials[material] : null);
                }
                int a = obj.FaceStart[f], end = obj.FaceStart[f + 1];
                for (int k = a + 1; k + 1 < end; k++)
                {
                    // Winding reversed (a, k+1, k) for the mirror into Unity's handedness.
                    tris.Add(VertexOf(a));
                    tris.Add(VertexOf(k + 1));
                    tris.Add(VertexOf(k));
                }
            }
            foreach (var g in groups.Values) layout.SubMeshes.Add(g.ToArray());
            layout.Vertices = vertices.ToArray();
            layout.VertexToPosition = map.ToArray();
            layout.Uv = hasUv ? uvs.ToArray() : null;
            layout.Normals = hasNormals ? normals.ToArray() : null;
            return layout;
        }
    }
}
