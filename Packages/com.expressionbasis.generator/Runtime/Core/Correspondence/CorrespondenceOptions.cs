namespace ExpressionBasis.Correspondence
{
    /// <summary>Weights of Sumner &amp; Popović's correspondence energy (algorithm.md §5).</summary>
    public sealed class CorrespondenceOptions
    {
        public double SmoothnessWeight { get; set; } = 1.0;
        public double IdentityWeight { get; set; } = 0.001;
        /// <summary>Closest-point weights of the rounds after the first (which has none), rising.
        /// Distances are measured in mean target edge lengths, so the weights do not depend on units.</summary>
        public double[] ClosestPointWeights { get; set; } = { 1, 10, 100, 1000, 5000 };
        /// <summary>Closest points and triangle matches farther than this fraction of the target's
        /// bounding-box diagonal are ignored (parts of one mesh that the other lacks).</summary>
        public double MaxDistance { get; set; } = 0.05;
        /// <summary>Start from the similarity alignment of the markers (off: the meshes are
        /// already in one frame and unit).</summary>
        public bool Align { get; set; } = true;
        /// <summary>Refuse a source piece (connected component) that no marker touches (the earlier rule,
        /// <c>--require-all-pieces</c>). Off: such pieces are left out of
        /// the fit and of M, so a whole head can drive a face from the face's markers alone.</summary>
        public bool RequireAllPieces { get; set; }
        /// <summary>Target triangles that the fit does not reach take their neighbours' partners
        /// for at most this many rings (edge-adjacent steps), with weights falling as
        /// 1 − r / (rings + 1); beyond, the transfer keeps them near the neutral. An uncovered region
        /// that lies within this many rings of the covered surface everywhere (a hole, a thin strip)
        /// is filled at full weight instead.</summary>
        public int CoverageRings { get; set; } = 3;
        /// <summary>Hold each marker's source vertex at its target vertex (the default). Off: the
        /// markers only align the meshes and say which pieces match (the marker suggestion's fit,
        /// whose provisional markers are not yet trusted); then <see cref="RestWeight"/> must be
        /// above 0 so that the first round is well posed.</summary>
        public bool HoldMarkers { get; set; } = true;
        /// <summary>With <see cref="HoldMarkers"/>: a marker whose confidence is below this (a suggested
        /// one, <c>suggest-markers</c>, that the tool was unsure of: its target vertex as likely on
        /// the other lip or a vertex along) is not held; it still aligns and matches pieces. A marker
        /// with no confidence (placed or moved by a person) is always held; 0 holds every marker.</summary>
        public double MinHeldConfidence { get; set; } = 0.35;

        /// <summary>Whether the fit holds <paramref name="pair"/> at its target vertex (<see cref="HoldMarkers"/>, <see cref="MinHeldConfidence"/>).</summary>
        public bool Holds(MarkerPair pair) => HoldMarkers && !(pair.Confidence < MinHeldConfidence);
        /// <summary>Pairs held at their target vertices even with <see cref="HoldMarkers"/> off: the
        /// few a user clicked, in the marker suggestion's fit, whose other markers are provisional.</summary>
        public MarkerSet AlsoHeld { get; set; }
        /// <summary>Each fitted vertex is pulled towards its aligned position with this weight (in
        /// mean target edge lengths, as the closest-point weights) in every round: 0 (the default)
        /// for none. With rising closest-point weights it makes the fit stiff at first and softer later.</summary>
        public double RestWeight { get; set; }
        /// <summary>Measure each round's distance to the target (a closest-point query per fitted
        /// vertex, as many as the round's own): on by default, for the report and the map file. Off
        /// for a fit whose rounds nobody reads (the marker suggestion's short re-pose fits): then
        /// <see cref="CorrespondenceRound.MeanDistance"/> and <see cref="CorrespondenceRound.MaxDistance"/> are NaN.</summary>
        public bool MeasureDistances { get; set; } = true;
    }

    /// <summary>The figures of one round, for progress and the report.</summary>
    public sealed class CorrespondenceRound
    {
        public double ClosestPointWeight { get; set; }
        public double Smoothness { get; set; }
        public double Identity { get; set; }
        public double ClosestPoint { get; set; }
        public double Energy => Smoothness + Identity + ClosestPoint;
        /// <summary>Distance of the deformed source's fitted vertices (those of the pieces with
        /// markers) to the target surface, ÷ the target diagonal.</summary>
        public double MeanDistance { get; set; }
        public double MaxDistance { get; set; }
        public int ClosestPointCount { get; set; }
        public double Seconds { get; set; }
        /// <summary>Of <see cref="Seconds"/>: finding the closest points (and adding their terms).</summary>
        public double ClosestPointSeconds { get; set; }
        /// <summary>Of <see cref="Seconds"/>: the numeric factorization and the solve.</summary>
        public double SolveSeconds { get; set; }
    }
}
