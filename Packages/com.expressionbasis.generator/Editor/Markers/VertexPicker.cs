using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Which vertex a click means: among vertices within <c>tolerance</c> of the mouse ray, the
    /// one nearest the camera, so a click on the face does not pick a vertex on the back of the
    /// head behind it.
    /// </summary>
    public static class VertexPicker
    {
        /// <returns>The vertex index, or −1; <paramref name="depth"/> is its distance along the ray.</returns>
        public static int Pick(Vector3[] vertices, Vector3 offset, Ray ray, float tolerance, out float depth)
        {
            int best = -1;
            depth = float.PositiveInfinity;
            var d = ray.direction.normalized;
            float tol2 = tolerance * tolerance;
            for (int i = 0; i < vertices.Length; i++)
            {
                var w = vertices[i] + offset - ray.origin;
                float t = Vector3.Dot(w, d);
                if (t < 0f) continue;
                if ((w - t * d).sqrMagnitude > tol2) continue;
                if (t < depth) { depth = t; best = i; }
            }
            return best;
        }
    }
}
