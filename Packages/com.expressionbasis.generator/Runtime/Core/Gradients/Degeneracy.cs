using ExpressionBasis.Geometry;

namespace ExpressionBasis.Gradients
{
    /// <summary>When a triangle has too little area to define a deformation gradient. Such
    /// triangles make W (and V) rank-deficient, so they leave the least-squares sum
    /// (algorithm.md §3) instead of producing NaN.</summary>
    public static class Degeneracy
    {
        /// <summary>Sine of the smallest angle below which a triangle counts as degenerate.</summary>
        public const double MinSine = 1e-10;

        /// <summary>Degenerate when the triangle's area is zero relative to its own edges, or its
        /// edges are zero relative to the mesh (<paramref name="lengthScale"/>, the bounding-box
        /// diagonal).</summary>
        public static bool IsDegenerate(Vec3 a, Vec3 b, Vec3 c, double lengthScale)
        {
            var e1 = b - a;
            var e2 = c - a;
            double l1 = e1.LengthSquared, l2 = e2.LengthSquared, l3 = (c - b).LengthSquared;
            double longest = System.Math.Max(l1, System.Math.Max(l2, l3));
            if (!(longest > 1e-24 * lengthScale * lengthScale)) return true;
            double twiceArea = Vec3.Cross(e1, e2).Length;
            // twiceArea = |e1||e2| sin θ ≥ ... compare with the product of the two longest edges.
            return !(twiceArea > MinSine * longest) || double.IsNaN(twiceArea);
        }
    }
}
