using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// The test that keeps a part one mesh has and the other lacks from being taken for a
    /// counterpart. A query point q (a vertex of the fitted source, or a triangle's centroid) and
    /// its closest point c on the other surface, at distance d, correspond only if no other part
    /// of q's own surface is much nearer to c: with d′ the distance from c back to q's surface,
    /// they do unless d &gt; 2 d′ + tolerance. Where the meshes overlap, the nearest part of q's
    /// surface to c is q's own neighbourhood (d′ ≈ d, or both ≈ 0 once the fit lies on the target),
    /// so every match stays. A part with no counterpart is not: a whole head's mouth socket behind
    /// a face's lips, its scalp past the face's hairline, its eye sockets behind the eyelids — the
    /// face of the template already lies on c, so d′ ≈ 0 — and, the other way, a whole head's neck
    /// under a face template's edge. Snapping those parts onto the surface would crumple them
    /// over it and pair their triangles with the ones there, spoiling the very places they touch
    /// (the whole ICT head onto its face alone: 0.2% → 2.3% mean error in jawOpen). The factor 2
    /// keeps matches across an inclined gap (the early rounds of the fit) up to 60°.
    /// </summary>
    public static class MutualClosest
    {
        /// <summary>In mean target edge lengths: what counts as lying on the surface.</summary>
        public const double Tolerance = 0.1;

        /// <summary>Whether <paramref name="own"/> (q's surface) has a point much nearer to
        /// <paramref name="c"/> than <paramref name="distance"/>: among its triangles whose normal
        /// agrees with <paramref name="normal"/> (the other surface's at c) and whose piece is allowed.</summary>
        public static bool AnotherPartIsNearer(TriangleTree own, Vec3 c, Vec3 normal, double distance, double tolerance,
                                               int[] trianglePiece, bool[] allowedPieces)
        {
            double bound = (distance - tolerance) / 2; // nearer than this rejects
            if (!(bound > 0)) return false;
            var back = own.Closest(c, normal, bound, trianglePiece, allowedPieces);
            return back.Found;
        }
    }
}
