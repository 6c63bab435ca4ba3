using System.Collections.Generic;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using UnityEngine;
using UnityEngine.Rendering;

namespace ExpressionBasis.Unity
{
    /// <summary>Core meshes → UnityEngine.Mesh, with the expressions as blendshapes.</summary>
    public static class UnityMeshBuilder
    {
        /// <summary>16-bit indices address at most this many vertices.</summary>
        public const int MaxUInt16Vertices = 65535;

        /// <summary>The Unity mesh for an OBJ, split at seams; <paramref name="layout"/> keeps the vertex → position map.</summary>
        public static Mesh FromObj(ObjMesh obj, out UnityMeshLayout layout)
        {
            layout = ObjToUnityLayout.Build(obj);
            return CreateMesh(layout, obj.Name);
        }

        public static Mesh CreateMesh(UnityMeshLayout layout, string name)
        {
            // The index format must be set before triangles that need it are assigned.
            var mesh = new Mesh
            {
                name = name,
                indexFormat = layout.VertexCount > MaxUInt16Vertices ? IndexFormat.UInt32 : IndexFormat.UInt16,
            };
            mesh.SetVertices(layout.Vertices);
            if (layout.Normals != null) mesh.SetNormals(layout.Normals);
            if (layout.Uv != null) mesh.uv = layout.Uv;
            mesh.subMeshCount = layout.SubMeshes.Count;
            for (int s = 0; s < layout.SubMeshes.Count; s++) mesh.SetTriangles(layout.SubMeshes[s], s);
            if (layout.Normals == null) mesh.RecalculateNormals();
            mesh.RecalculateBounds();
            return mesh;
        }

        /// <summary>
        /// Adds one single-frame blendshape (weight 100) per expression. <paramref name="neutral"/>,
        /// <paramref name="shapes"/> and <paramref name="triangles"/> are in the core's space, over
        /// the positions that <paramref name="layout"/>'s map points to.
        /// </summary>
        public static void AddBlendShapes(Mesh mesh, UnityMeshLayout layout, Vec3[] neutral, int[] triangles,
                                          IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            var neutralNormals = PositionNormals.Compute(neutral, triangles);
            for (int i = 0; i < shapes.Count; i++)
            {
                var dv = BlendShapeDeltas.Positions(layout.VertexToPosition, neutral, shapes[i]);
                var dn = BlendShapeDeltas.Normals(layout.VertexToPosition, neutralNormals, shapes[i], triangles);
                mesh.AddBlendShapeFrame(names[i], FullWeight, dv, dn, null);
            }
        }

        /// <summary>The frame weight at which a blendshape reaches the transferred expression.</summary>
        public const float FullWeight = 100f;
    }
}
