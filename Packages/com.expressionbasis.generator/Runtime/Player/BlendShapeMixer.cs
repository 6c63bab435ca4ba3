using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// The vertices a SkinnedMeshRenderer would show for given weights (single-frame shapes at
    /// weight 100: neutral + Σ wᵢ/100 · Δᵢ). The window's preview draws a plain mesh with these,
    /// since PreviewRenderUtility draws meshes, not renderers.
    /// Weights are given by blendshape name, never by position: a Unity mesh target keeps its own
    /// blendshapes first and gets the new ones after them, so the i-th expression is not the
    /// mesh's i-th shape. Names resolve as <see cref="BlendShapeWeightMap"/> resolves them (exact,
    /// then ignoring case); a name the mesh lacks moves nothing; of two rows naming one shape the
    /// last one counts.
    /// </summary>
    public static class BlendShapeMixer
    {
        /// <param name="names">The blendshape each weight drives.</param>
        /// <param name="weights">0–100 per name (<paramref name="names"/>[i] gets <paramref name="weights"/>[i]).</param>
        public static Vector3[] Mix(Mesh mesh, IReadOnlyList<string> names, IReadOnlyList<float> weights)
        {
            var result = mesh.vertices;
            int n = result.Length;
            var map = new BlendShapeWeightMap(mesh);
            var byShape = new Dictionary<int, float>();
            for (int i = 0; i < names.Count && i < weights.Count; i++)
            {
                int s = map.IndexOf(names[i]);
                if (s >= 0) byShape[s] = weights[i];
            }
            var delta = new Vector3[n];
            foreach (var kv in byShape)
            {
                int s = kv.Key;
                float w = kv.Value;
                if (w == 0f) continue;
                int last = mesh.GetBlendShapeFrameCount(s) - 1;
                if (last < 0) continue;
                float frameWeight = mesh.GetBlendShapeFrameWeight(s, last);
                mesh.GetBlendShapeFrameVertices(s, last, delta, null, null);
                float k = frameWeight != 0f ? w / frameWeight : 0f;
                for (int v = 0; v < n; v++) result[v] += k * delta[v];
            }
            return result;
        }
    }
}
