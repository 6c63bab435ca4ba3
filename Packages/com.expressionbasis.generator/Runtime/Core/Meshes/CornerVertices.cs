using System.Collections.Generic;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// A mesh's faces as renderers want them: one vertex per distinct (position, UV[, normal])
    /// corner — positions are duplicated only along seams — and triangles grouped per material in
    /// the order materials are first used, each face fanned as the core fans it (a, k, k+1).
    /// Shared by the glTF writer and Unity's mesh builder; <see cref="Position"/> maps every vertex
    /// back to its OBJ position, so each copy gets that position's delta.
    /// </summary>
    public sealed class CornerVertices
    {
        /// <summary>Per vertex: its OBJ position, texture coordinate and normal (−1 where none).</summary>
        public int[] Position { get; }
        public int[] TexCoord { get; }
        public int[] Normal { get; }
        /// <summary>Per group: vertex indices, three per triangle.</summary>
        public List<int[]> Groups { get; } = new List<int[]>();
        /// <summary>Per group: the material index into <see cref="ObjMesh.Materials"/>, −1 for none.</summary>
        public List<int> GroupMaterial { get; } = new List<int>();
        public int Count => Position.Length;

        public CornerVertices(ObjMesh m, bool splitAtNormals)
        {
            bool hasUv = m.TexCoords.Length > 0, hasNormals = splitAtNormals && m.Normals.Length > 0;
            var index = new Dictionary<(int p, int t, int n), int>();
            var position = new List<int>();
            var texCoord = new List<int>();
            var normal = new List<int>();
            var groups = new Dictionary<int, List<int>>();
            int VertexOf(int corner)
            {
                var key = (m.CornerPosition[corner], hasUv ? m.CornerTexCoord[corner] : -1, hasNormals ? m.CornerNormal[corner] : -1);
                if (index.TryGetValue(key, out int v)) return v;
                v = position.Count;
                index.Add(key, v);
                position.Add(key.Item1);
                texCoord.Add(key.Item2);
                normal.Add(key.Item3);
                return v;
            }
            for (int f = 0; f < m.FaceCount; f++)
            {
                int material = f < m.FaceMaterial.Length ? m.FaceMaterial[f] : -1;
                if (!groups.TryGetValue(material, out var triangles))
                {
                    triangles = new List<int>();
                    groups.Add(material, triangles);
                    GroupMaterial.Add(material);
                }
                int a = m.FaceStart[f];
                for (int k = a + 1; k + 1 < m.FaceStart[f + 1]; k++)
                {
                    triangles.Add(VertexOf(a));
                    triangles.Add(VertexOf(k));
                    triangles.Add(VertexOf(k + 1));
                }
            }
            foreach (var material in GroupMaterial) Groups.Add(groups[material].ToArray());
            Position = position.ToArray();
            TexCoord = texCoord.ToArray();
            Normal = normal.ToArray();
        }
    }
}
