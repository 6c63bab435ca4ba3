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
        /// the positions that <paramref name="layout"/>'s map points to. Shapes the mesh already
        /// has under one of <paramref name="names"/> are replaced; its other shapes are kept
        /// (<see cref="BlendShapeMerge"/>).
        /// </summary>
        public static void AddBlendShapes(Mesh mesh, UnityMeshLayout layout, Vec3[] neutral, int[] triangles,
                                          IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            if (mesh.vertexCount != layout.VertexCount)
                throw new System.InvalidOperationException($"{mesh.name}: has {mesh.vertexCount} vertices but the transfer was computed for {layout.VertexCount}; was the mesh changed while Generate ran?");
            var neutralNormals = MeshAdjacency.VertexNormals(neutral, triangles);
            var dv = new Vector3[shapes.Count][];
            var dn = new Vector3[shapes.Count][];
            for (int i = 0; i < shapes.Count; i++)
            {
                dv[i] = BlendShapeDeltas.Positions(layout.VertexToPosition, neutral, shapes[i]);
                dn[i] = BlendShapeDeltas.Normals(layout.VertexToPosition, neutralNormals, shapes[i], triangles);
            }
            BlendShapeMerge.Apply(mesh, names, dv, dn, FullWeight);
        }

        /// <summary>
        /// For a Unity mesh target: a copy of <paramref name="target"/> (Object.Instantiate, so
        /// bone weights, bind poses, tangents, every UV channel, colours, submeshes and its own
        /// blendshapes are all kept) with the expressions added as blendshapes. The target itself
        /// is not changed. <paramref name="layout"/> must be the target's welding
        /// (<see cref="MeshWelder.Weld(Mesh)"/>), whose vertices are the target's in order.
        /// </summary>
        public static Mesh CopyWithBlendShapes(Mesh target, string name, UnityMeshLayout layout, Vec3[] neutral, int[] triangles,
                                               IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            var mesh = Object.Instantiate(target);
            mesh.name = name;
            mesh.hideFlags = HideFlags.None; // saved as a new asset, whatever the original's flags
            AddBlendShapes(mesh, layout, neutral, triangles, shapes, names);
            return mesh;
        }

        /// <summary>The frame weight at which a blendshape reaches the transferred expression.</summary>
        public const float FullWeight = 100f;
    }
}
