using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Where the preview draws one mesh: scaled to a unit sphere and centred at (x, 0, 0). Fitted
    /// once from the neutral's vertices and then kept for every mix of weights, so the face does
    /// not jump or shrink when an expression opens the mouth.
    /// </summary>
    public sealed class PreviewFraming
    {
        public Vector3 Translation;
        public float Scale;

        public static PreviewFraming Fit(Vector3[] neutral, float x)
        {
            MeshBounds.Sphere(neutral, out var center, out float radius);
            float s = 1f / radius;
            return new PreviewFraming { Scale = s, Translation = new Vector3(x, 0f, 0f) - s * center };
        }

        /// <summary>Where a vertex at <paramref name="v"/> is drawn.</summary>
        public Vector3 Apply(Vector3 v) => Scale * v + Translation;
    }
}
