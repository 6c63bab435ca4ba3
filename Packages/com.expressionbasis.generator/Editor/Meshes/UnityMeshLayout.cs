using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// A mesh as Unity stores it (one UV and one normal per vertex, triangles per submesh), in
    /// Unity's handedness, with the map back to the OBJ position each vertex is a copy of.
    /// The map is what lets every copy of a position receive that position's blendshape delta.
    /// </summary>
    public sealed class UnityMeshLayout
    {
        public Vector3[] Vertices { get; set; }
        /// <summary>Null when the source had no normals (then they are recalculated).</summary>
        public Vector3[] Normals { get; set; }
        /// <summary>Null when the source had no texture coordinates.</summary>
        public Vector2[] Uv { get; set; }
        /// <summary>Triangles of each submesh (one per OBJ material, in order of first use).</summary>
        public List<int[]> SubMeshes { get; } = new List<int[]>();
        /// <summary>Names of the submeshes' materials (null for faces with no usemtl).</summary>
        public List<string> SubMeshMaterials { get; } = new List<string>();
        /// <summary>VertexToPosition[v]: the OBJ position (or welded position) Unity vertex v copies.</summary>
        public int[] VertexToPosition { get; set; }
        public int PositionCount { get; set; }

        public int VertexCount => Vertices.Length;
    }
}
