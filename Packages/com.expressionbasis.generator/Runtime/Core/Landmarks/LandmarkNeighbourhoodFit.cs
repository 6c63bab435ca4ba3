using System.Linq;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// Each landmark placed by its own neighbourhood: the posed template's vertices within
    /// <see cref="Radius"/> (÷ the target's diagonal) of the landmark, registered onto the target
    /// by ICP with scale (<see cref="ScaledIcp"/>), starting from the similarity that best maps
    /// that neighbourhood to where the non-rigid fit put it; the landmark goes where that
    /// similarity takes it. Why: the non-rigid fit keeps the template's proportions along the
    /// surface (its smoothness is the same for any uniform size), so a feature of other
    /// proportions than the whole face (a narrower mouth, eyes closer together) is fitted about a
    /// target edge off; the neighbourhood's own rigid shape, with its curvature (a lip's
    /// contour, an eye's corner), finds the feature's place and size. On a smooth patch the
    /// closest points are the fit's own, so the landmark stays where the fit put it.
    /// </summary>
    public static class LandmarkNeighbourhoodFit
    {
        /// <summary>Neighbourhood radius ÷ the target's diagonal: a feature and its surroundings
        /// (on a face, a mouth corner's patch reaches the lips' middle).</summary>
        public const double Radius = 0.04;
        const int Rounds = 10;

        /// <summary>The landmarks' refined positions in the target's frame, in <paramref name="landmarks"/>' order
        /// (the fitted position where a neighbourhood has too few vertices or the ICP fails).</summary>
        public static Vec3[] Place(Vec3[] posed, Vec3[] posedNormals, Vec3[] fitted, bool[] inFit, LandmarkSet landmarks,
                                   TriangleTree target, double targetDiagonal)
        {
            var placed = new Vec3[landmarks.Landmarks.Count];
            double radius = Radius * targetDiagonal;
            Parallel.For(0, placed.Length, new ParallelOptions { MaxDegreeOfParallelism = System.Environment.ProcessorCount }, i =>
            {
                int l = landmarks.Landmarks[i].Vertex;
                placed[i] = fitted[l];
                var patch = Enumerable.Range(0, posed.Length)
                    .Where(v => inFit[v] && posedNormals[v].LengthSquared > 0 && (posed[v] - posed[l]).Length < radius).ToList();
                if (patch.Count < 8) return;
                var points = patch.Select(v => posed[v]).ToArray();
                var start = SimilarityTransform.Fit(points, patch.Select(v => fitted[v]).ToList());
                if (!(start.Scale > 0) || !start.Translation.IsFinite) return;
                var icp = ScaledIcp.Run(points, patch.Select(v => posedNormals[v]).ToArray(), Bounds.Diagonal(points), target, start, Rounds);
                var moved = icp.Transform.Apply(posed[l]);
                // A registration that wandered off (a patch sliding along a smooth surface) is not trusted.
                if (icp.Residual < double.PositiveInfinity && moved.IsFinite && (moved - fitted[l]).Length < 0.5 * radius) placed[i] = moved;
            });
            return placed;
        }
    }
}
