using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// The vertices a SkinnedMeshRenderer would show for given weights (single-frame shapes at
    /// weight 100: neutral + Σ wᵢ/100 · Δᵢ). The window's preview draws a plain mesh with these,
    /// since PreviewRenderUtility draws meshes, not renderers.
    /// </summary>
    public static class BlendShapeMixer
    {
        public static Vector3[] Mix(Mesh mesh, IReadOnlyList<float> weights)
        {
            var result = mesh.vertices;
            int n = result.Length;
            var delta = new Vector3[n];
            for (int s = 0; s < mesh.blendShapeCount && s < weights.Count; s++)
            {
                float w = weights[s];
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
