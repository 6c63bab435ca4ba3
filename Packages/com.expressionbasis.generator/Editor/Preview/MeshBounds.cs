using System;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Centre and radius of a vertex set, for framing previews and placing meshes side by side.</summary>
    public static class MeshBounds
    {
        public static void Sphere(Vector3[] vertices, out Vector3 center, out float radius)
        {
            if (vertices.Length == 0) { center = Vector3.zero; radius = 1f; return; }
            var min = vertices[0];
            var max = vertices[0];
            foreach (var v in vertices)
            {
                min = new Vector3(Math.Min(min.x, v.x), Math.Min(min.y, v.y), Math.Min(min.z, v.z));
                max = new Vector3(Math.Max(max.x, v.x), Math.Max(max.y, v.y), Math.Max(max.z, v.z));
            }
            center = 0.5f * (min + max);
            radius = Math.Max(1e-6f, 0.5f * (max - min).magnitude);
        }
    }
}
