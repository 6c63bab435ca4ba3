namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Closure (issue 8): what meets on the template meets on the target. Lengths are fractions of
    /// the source neutral's bounding-box diagonal; see <see cref="ContactPairs"/> for the rule.
    /// </summary>
    public sealed class ClosureOptions
    {
        /// <summary>Two vertices count as apart in the neutral above this distance.</summary>
        public double MinNeutralGap { get; set; } = 0.003;
        /// <summary>... and as touching in the shape at most this far apart ...</summary>
        public double ContactTolerance { get; set; } = 0.01;
        /// <summary>... and at most this share of their neutral distance.</summary>
        public double MaxGapRatio { get; set; } = 0.2;
        /// <summary>... and the path along the neutral's edges between them is at least this many
        /// times their neutral distance (two surfaces, not one compressed).</summary>
        public double MinSurfaceRatio { get; set; } = 2;
        /// <summary>... the neutral distance in that rule capped at this (the path search stays local).</summary>
        public double SurfaceSearchCap { get; set; } = 0.02;
        /// <summary>Pairs may join two connected pieces (off: both in one piece, as the lids and the
        /// lips are on a face; the layers over it — lashes, occlusion — are not contacts).</summary>
        public bool AcrossPieces { get; set; }
        /// <summary>A vertex that the shape moves by more than this can start a pair.</summary>
        public double MovedTolerance { get; set; } = 1e-4;
    }
}
