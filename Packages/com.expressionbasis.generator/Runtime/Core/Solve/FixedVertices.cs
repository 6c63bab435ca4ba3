using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>Why a target vertex is held rather than solved for.</summary>
    public enum FixedKind : byte
    {
        Free = 0,
        /// <summary>No source expression moves it: held at the target neutral (removes drift).</summary>
        Pinned,
        /// <summary>The one vertex of a piece that has no pinned vertex (teeth, an eyeball).</summary>
        Anchor,
        /// <summary>Touched by no usable triangle (unreferenced, or only in degenerate ones).</summary>
        Isolated,
        /// <summary>In a piece the template reaches, but beyond its reach (no triangle of it has a
        /// partner in M): held at the target neutral.</summary>
        Uncovered,
        /// <summary>In a target piece with no counterpart (no marker on it, no partner in M): held
        /// at the neutral, or moved rigidly with the transferred surface nearest to it.</summary>
        Unmatched,
    }

    /// <summary>
    /// Gradients fix shape, not position (algorithm.md §3): every connected piece of the target
    /// needs at least one fixed vertex, else Gᵀ G is singular. This decides which vertices are
    /// fixed; the set is the same for every expression, so one factorization serves them all.
    /// </summary>
    public sealed class FixedVertices
    {
        public FixedKind[] Kind { get; }
        public int ComponentCount { get; }
        public int PinnedCount { get; }
        public int AnchorCount { get; }
        public int IsolatedCount { get; }
        public int UncoveredCount { get; }
        public int UnmatchedCount { get; }
        /// <summary>Anchors and isolated vertices: their position follows the mapped source displacement.</summary>
        public int[] Moving { get; }
        /// <summary>Each vertex's piece (connected through used triangles), 0 … ComponentCount − 1;
        /// −1 for isolated vertices.</summary>
        public int[] Piece { get; }

        FixedVertices(FixedKind[] kind, int components, int[] moving, int[] piece)
        {
            Kind = kind;
            Piece = piece;
            ComponentCount = components;
            Moving = moving;
            foreach (var k in kind)
            {
                if (k == FixedKind.Pinned) PinnedCount++;
                else if (k == FixedKind.Anchor) AnchorCount++;
                else if (k == FixedKind.Isolated) IsolatedCount++;
                else if (k == FixedKind.Uncovered) UncoveredCount++;
                else if (k == FixedKind.Unmatched) UnmatchedCount++;
            }
        }

        public bool IsFixed(int v) => Kind[v] != FixedKind.Free;

        /// <summary>
        /// <paramref name="usedTriangle"/>: target triangles in the least-squares sum.
        /// <paramref name="still"/>: target vertices that no expression moves (null: pin nothing).
        /// <paramref name="held"/>: vertices the caller holds itself (<see cref="FixedKind.Uncovered"/>,
        /// <see cref="FixedKind.Unmatched"/>; <see cref="FixedKind.Free"/> elsewhere; null: none).
        /// A piece (connected by used triangles) without a still vertex gets one anchor, the vertex
        /// nearest the centroid of its <paramref name="anchorable"/> vertices (null: all; those the
        /// template covers, so that the anchor's sampled displacement is the template's own). Held
        /// vertices do not stand in for it: they hold what the template does not reach, through
        /// the light membrane of <see cref="TargetCoverage"/>, and the piece's position is the
        /// template's to give.
        /// </summary>
        public static FixedVertices Plan(Vec3[] target, int[] triangles, bool[] usedTriangle, bool[] still, FixedKind[] held = null,
                                         bool[] anchorable = null)
        {
            int n = target.Length;
            var piece = MeshAdjacency.Pieces(n, triangles, usedTriangle, out int pieces);
            var kind = new FixedKind[n];
            var moving = new List<int>();
            var hasPin = new bool[pieces];
            var sum = new Vec3[pieces];
            var count = new int[pieces];
            for (int v = 0; v < n; v++)
            {
                int r = piece[v];
                if (held != null && held[v] != FixedKind.Free)
                {
                    kind[v] = held[v];
                    continue;
                }
                if (r < 0)
                {
                    kind[v] = FixedKind.Isolated; // touched by no used triangle
                    moving.Add(v);
                    continue;
                }
                if (still != null && still[v]) { kind[v] = FixedKind.Pinned; hasPin[r] = true; }
            }
            // Anchor candidates: the free vertices the template covers, or every free one of a piece that has none.
            var candidates = new int[pieces];
            for (int v = 0; v < n; v++)
                if (piece[v] >= 0 && kind[v] == FixedKind.Free && (anchorable == null || anchorable[v])) candidates[piece[v]]++;
            for (int v = 0; v < n; v++)
            {
                int r = piece[v];
                if (r < 0 || kind[v] != FixedKind.Free || (candidates[r] > 0 && anchorable != null && !anchorable[v])) continue;
                sum[r] += target[v];
                count[r]++;
            }
            var best = new int[pieces];
            var bestDistance = new double[pieces];
            for (int r = 0; r < pieces; r++) { best[r] = -1; bestDistance[r] = double.MaxValue; }
            for (int v = 0; v < n; v++)
            {
                int r = piece[v];
                if (r < 0 || hasPin[r] || kind[v] != FixedKind.Free || count[r] == 0) continue;
                if (candidates[r] > 0 && anchorable != null && !anchorable[v]) continue;
                double d = (target[v] - sum[r] / count[r]).LengthSquared;
                if (d < bestDistance[r]) { bestDistance[r] = d; best[r] = v; }
            }
            for (int r = 0; r < pieces; r++)
            {
                if (best[r] < 0) continue;
                kind[best[r]] = FixedKind.Anchor;
                moving.Add(best[r]);
            }
            moving.Sort();
            return new FixedVertices(kind, pieces, moving.ToArray(), piece);
        }
    }
}
