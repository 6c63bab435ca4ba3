using System.Collections.Generic;
using ExpressionBasis.Meshes;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Splits an OBJ mesh into Unity vertices: one per distinct (position, UV, normal) corner
    /// (<see cref="CornerVertices"/>, as the glTF writer splits them), so positions are duplicated
    /// only along UV and normal seams, and one submesh per material in order of first use. Unity's
    /// handedness is the mirror of the OBJ's: x negated, each triangle's winding reversed.
    /// Blendshape deltas go through <see cref="UnityMeshLayout.VertexToPosition"/>; the math uses
    /// the core's own triangles, so nothing relies on the submeshes' triangle order.
    /// </summary>
    public static class ObjToUnityLayout
    {
        public static UnityMeshLayout Build(ObjMesh obj)
        {
            var split = new CornerVertices(obj, splitAtNormals: true);
            bool hasUv = obj.TexCoords.Length > 0;
            bool hasNormals = obj.Normals.Length > 0;
            var layout = new UnityMeshLayout { PositionCount = obj.VertexCount };
            var vertices = new Vector3[split.Count];
            var uvs = hasUv ? new Vector2[split.Count] : null;
            var normals = hasNormals ? new Vector3[split.Count] : null;
            for (int v = 0; v < split.Count; v++)
            {
                vertices[v] = Handedness.ToUnity(obj.Positions[split.Position[v]]);
                int t = split.TexCoord[v], n = split.Normal[v];
                if (hasUv) uvs[v] = t >= 0 ? new Vector2((float)obj.TexCoords[2 * t], (float)obj.TexCoords[2 * t + 1]) : Vector2.zero;
                if (hasNormals) normals[v] = n >= 0 ? Handedness.ToUnity(obj.Normals[n]).normalized : Vector3.zero;
            }
            for (int g = 0; g < split.Groups.Count; g++)
            {
                var triangles = (int[])split.Groups[g].Clone();
                for (int i = 0; i < triangles.Length; i += 3)
                    (triangles[i + 1], triangles[i + 2]) = (triangles[i + 2], triangles[i + 1]); // mirrored: winding reversed
                layout.SubMeshes.Add(triangles);
                int material = split.GroupMaterial[g];
                layout.SubMeshMaterials.Add(material >= 0 ? obj.Materials[material] : null);
            }
            layout.Vertices = vertices;
            layout.VertexToPosition = split.Position;
            layout.Uv = uvs;
            layout.Normals = normals;
            return layout;
        }
    }
}
