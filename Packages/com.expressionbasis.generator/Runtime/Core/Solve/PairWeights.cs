using System;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The weight of each pair (s, t) of M in the least-squares sum of equation (8), and in every
    /// other sum over M (the pieces' affine fits, the residual statistic): M's own weight times the
    /// smaller of the two triangles' areas (the source's aligned into the target's frame), and 0
    /// for a pair left out (a degenerate triangle on either side, or M's weight 0).
    /// <para>
    /// Why the area. The plain sum of the paper weighs every pair alike, so a sliver's term counts
    /// as much as a whole triangle's, and a sliver's source gradient Ṽ V⁻¹ is unreliable in
    /// proportion to its thinness: across its small height it divides the expression's curvature
    /// by the sine of its smallest angle, and the result outside its 1-ring moved by 38% of the
    /// largest displacement at a sine of 1e-2, 3,800% at 1e-4. Weighting by area makes the sum
    /// the discrete form of the integral of ‖S − T‖² over the surface (its normal matrix is then
    /// the cotangent Laplacian): a triangle speaks for the surface it covers, and a sliver, whose
    /// area is proportional to its sine, for almost none, which cancels the 1/sine. The smaller
    /// of the two areas bounds what the pair's triangles have in common (across topologies a pair
    /// overlaps by at most the smaller triangle), so a triangle thin on either side counts for
    /// little; on the target side that also keeps a sliver's stiffness, 1/sine² unweighted, at
    /// 1/sine.
    /// </para>
    /// <para>
    /// Where the source's gradients can be matched exactly (a target that is the source moved,
    /// rotated, scaled, or re-tessellated with the exact map), every term vanishes at the same
    /// optimum, so that optimum, and the transfer's exactness, do not depend on the weights.
    /// </para>
    /// </summary>
    public static class PairWeights
    {
        public static double[] Compute(TriangleMap map, bool[] targetValid, bool[] sourceValid,
                                       Vec3[] target, int[] targetTriangles, Vec3[] alignedSource, int[] sourceTriangles)
        {
            var w = new double[map.Count];
            for (int p = 0; p < map.Count; p++)
            {
                int s = map.Source[p], t = map.Target[p];
                if (!(targetValid[t] && sourceValid[s] && map.Weight[p] > 0)) continue;
                w[p] = map.Weight[p] * Math.Min(Area(target, targetTriangles, t), Area(alignedSource, sourceTriangles, s));
            }
            return w;
        }

        static double Area(Vec3[] p, int[] triangles, int j)
        {
            var a = p[triangles[3 * j]];
            return 0.5 * Vec3.Cross(p[triangles[3 * j + 1]] - a, p[triangles[3 * j + 2]] - a).Length;
        }
    }
}
