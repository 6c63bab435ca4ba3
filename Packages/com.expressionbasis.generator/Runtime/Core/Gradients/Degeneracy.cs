using ExpressionBasis.Geometry;

namespace ExpressionBasis.Gradients
{
    /// <summary>
    /// When a triangle is too thin to define a deformation gradient, judged by its conditioning,
    /// not only by zero area: W⁺ (equations (4)–(5)) and V⁻¹ (equation (1)) have condition numbers
    /// that grow like 1 over the sine of the triangle's smallest angle. Thinness is a matter of
    /// degree, so it is handled in two steps:
    /// <list type="bullet">
    /// <item>Every triangle's term is weighted by its area (Solve/PairWeights). That is what keeps a
    /// thin triangle from spoiling the result: its source gradient magnifies the expression's
    /// curvature across it by 1/sine, and its area, proportional to the sine, cancels that.</item>
    /// <item>Below <see cref="MinSine"/> a triangle leaves the sum altogether (a vertex that no
    /// remaining triangle touches is then held, Solve/FixedVertices), for round-off: even
    /// area-weighted, a sliver's term multiplies the normal matrix's condition number by 1/sine.</item>
    /// </list>
    /// Neither step costs exactness: where the source's gradients can be matched exactly (the
    /// target is the source moved, rotated, scaled) the remaining terms all vanish at the same
    /// optimum, whatever their weights and whichever triangles left. Well-shaped triangles are
    /// never left out.
    /// </summary>
    public static class Degeneracy
    {
        /// <summary>
        /// Sine of the smallest angle below which a triangle counts as degenerate (about 0.006°).
        /// The apex is then a ten-thousandth of the edge length off the opposite edge: on a mesh a
        /// hundred edges across that is the last digit an OBJ file written with 6 significant
        /// digits keeps, so the triangle's shape is write-out noise; and the sliver multiplies the
        /// normal matrix's condition number by at most 1e4 (of a double's 16 digits the solve
        /// keeps about 12). Measured on a 12 × 12 grid transferring onto itself, a sliver kept in
        /// the sum costs 7e-13 of the largest displacement at 1e-4, 1e-8 at 1e-8.
        /// </summary>
        public const double MinSine = 1e-4;

        /// <summary>
        /// The sine of the triangle's smallest angle, 0 for a zero-area (or non-finite) triangle.
        /// The smallest angle is opposite the shortest edge, between the two longest, so it is
        /// twice the area over the product of the two longest edges.
        /// </summary>
        public static double SmallestAngleSine(Vec3 a, Vec3 b, Vec3 c)
        {
            double l1 = (b - a).Length, l2 = (c - a).Length, l3 = (c - b).Length;
            double longest = System.Math.Max(l1, System.Math.Max(l2, l3));
            double shortest = System.Math.Min(l1, System.Math.Min(l2, l3));
            double middle = l1 + l2 + l3 - longest - shortest;
            double twiceArea = Vec3.Cross(b - a, c - a).Length;
            double sine = twiceArea / (longest * middle);
            return sine > 0 ? System.Math.Min(sine, 1) : 0; // NaN (0/0, or non-finite input) reads as 0
        }

        /// <summary>Degenerate when the triangle's smallest angle has a sine below
        /// <see cref="MinSine"/>, or its edges are zero relative to the mesh
        /// (<paramref name="lengthScale"/>, the bounding-box diagonal).</summary>
        public static bool IsDegenerate(Vec3 a, Vec3 b, Vec3 c, double lengthScale)
        {
            double longest = System.Math.Max((b - a).LengthSquared, System.Math.Max((c - a).LengthSquared, (c - b).LengthSquared));
            if (!(longest > 1e-24 * lengthScale * lengthScale)) return true;
            return !(SmallestAngleSine(a, b, c) >= MinSine);
        }
    }
}
