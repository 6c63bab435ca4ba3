using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// What <see cref="ContactPairs"/> needs of the neutral mesh, worked out once for all of its
    /// shapes (the vertices that may be in a pair, the pieces, the edge lists); then
    /// <see cref="Find"/> per shape, safe to call from several threads at once with one
    /// <see cref="Worker"/> each.
    /// </summary>
    public sealed class ContactSearch
    {
        readonly Vec3[] _neutral;
        readonly ClosureOptions _options;
        readonly int[] _may;        // the vertices that may be in a pair
        readonly int[] _piece;
        readonly EdgeLists _edges;

        /// <param name="only">Vertices that may be in a pair (null: all that a triangle uses):
        /// closure passes the source vertices that are transferred, as a pair with any other has
        /// no place on the target.</param>
        public ContactSearch(Vec3[] neutral, int[] triangles, ClosureOptions options, bool[] only = null)
        {
            _neutral = neutral;
            _options = options;
            var used = new bool[neutral.Length];
            foreach (int t in triangles) used[t] = true;
            var may = new List<int>();
            for (int v = 0; v < neutral.Length; v++)
                if (used[v] && (only == null || only[v])) may.Add(v);
            _may = may.ToArray();
            _piece = options.AcrossPieces ? null : MeshAdjacency.Pieces(neutral.Length, triangles, null, out _);
            _edges = new EdgeLists(neutral.Length, triangles);
        }

        /// <summary>One thread's working memory, reused from shape to shape.</summary>
        public sealed class Worker
        {
            internal readonly double[] Motion;
            internal readonly int[] Taken;
            internal readonly ContactGrid Coarse = new ContactGrid(), Fine = new ContactGrid();
            internal int Stamp;
            internal readonly SurfacePath Path;
            internal readonly List<int> Starts = new List<int>(), InBox = new List<int>();
            internal readonly List<ContactPair> Candidates = new List<ContactPair>();

            internal Worker(ContactSearch search)
            {
                int n = search._neutral.Length;
                Motion = new double[n];
                Taken = new int[n];
                Path = new SurfacePath(search._neutral, search._edges);
            }
        }

        public Worker NewWorker() => new Worker(this);

        public List<ContactPair> Find(Vec3[] shape, double diagonal) => Find(shape, diagonal, NewWorker());

        public List<ContactPair> Find(Vec3[] shape, double diagonal, Worker w)
        {
            var result = new List<ContactPair>();
            var neutral = _neutral;
            int n = neutral.Length;
            if (n == 0 || !(diagonal > 0)) return result;
            double apart = _options.MinNeutralGap * diagonal;
            double touch = _options.ContactTolerance * diagonal;
            if (!(touch > 0)) return result; // nothing can touch (and a grid needs cells of some size)
            double moved = _options.MovedTolerance * diagonal;
            double ratio = _options.MaxGapRatio;
            // Bounds that prune the search without changing its result. With m the distance a
            // vertex moves, d0 − d1 ≤ m_a + m_b; a pair has d1 ≤ ratio·d0 and d0 > apart, so
            // (1 − ratio) d0 ≤ m_a + m_b: the vertex that moves more (the pair's a) moves more than
            // ½ (1 − ratio) apart, and its partner lies within 2 ratio / (1 − ratio) · m_a of it in
            // the shape. Each pair is looked at once, from its a; small movers search a small ball.
            double mustMove = Math.Max(moved, 0.5 * (1 - ratio) * apart);
            double reach = ratio < 1 ? 2 * ratio / (1 - ratio) : double.PositiveInfinity;
            var motion = w.Motion;
            var starts = w.Starts;
            starts.Clear();
            foreach (int v in _may)
            {
                double m = (shape[v] - neutral[v]).Length;
                motion[v] = m;
                if (m > mustMove) starts.Add(v);
            }
            if (starts.Count == 0) return result;

            // Partners lie within `touch` of a start: only the vertices in the starts' box, grown
            // by that, go into the grids (a blink's search covers the lids, not the head).
            var low = shape[starts[0]];
            var high = low;
            foreach (int a in starts) { low = Vec3.Min(low, shape[a]); high = Vec3.Max(high, shape[a]); }
            var grow = new Vec3(touch, touch, touch);
            low -= grow;
            high += grow;
            var inBox = w.InBox;
            inBox.Clear();
            foreach (int v in _may)
            {
                var p = shape[v];
                if (p.X >= low.X && p.Y >= low.Y && p.Z >= low.Z && p.X <= high.X && p.Y <= high.Y && p.Z <= high.Z) inBox.Add(v);
            }
            // Starts whose ball is at most a quarter of `touch` (those that move little: over half
            // of them on the ICT head) search a grid four times finer.
            const int FineDivisions = 4;
            double fineCell = touch / FineDivisions;
            bool needFine = false, needCoarse = false;
            foreach (int a in starts)
                if (reach * motion[a] <= fineCell) needFine = true;
                else needCoarse = true;
            if (needCoarse) w.Coarse.Build(inBox, shape, neutral, motion, _piece, touch);
            if (needFine) w.Fine.Build(inBox, shape, neutral, motion, _piece, fineCell);
            var candidates = w.Candidates;
            candidates.Clear();
            foreach (int a in starts)
            {
                double radius = Math.Min(touch, reach * motion[a]);
                (radius <= fineCell ? w.Fine : w.Coarse).Candidates(a, shape[a], neutral[a], motion[a], _piece != null ? _piece[a] : 0,
                                                                    radius, touch, apart, ratio, candidates);
            }
            // A bucket can hold two of the cells around a vertex: the same pair twice.
            candidates.Sort((p, q) => p.A != q.A ? p.A.CompareTo(q.A) : p.B.CompareTo(q.B));
            int kept = 0;
            for (int i = 0; i < candidates.Count; i++)
                if (kept == 0 || candidates[i].A != candidates[kept - 1].A || candidates[i].B != candidates[kept - 1].B)
                    candidates[kept++] = candidates[i];
            candidates.RemoveRange(kept, candidates.Count - kept);
            candidates.Sort((p, q) => (p.ShapeDistance / p.NeutralDistance).CompareTo(q.ShapeDistance / q.NeutralDistance));
            // Greedy, smallest ratio first; each vertex in at most one pair (Taken == this call's stamp).
            if (++w.Stamp == int.MaxValue) { Array.Clear(w.Taken, 0, w.Taken.Length); w.Stamp = 1; }
            int stamp = w.Stamp;
            foreach (var p in candidates)
            {
                if (w.Taken[p.A] == stamp || w.Taken[p.B] == stamp) continue;
                double limit = _options.MinSurfaceRatio * Math.Min(p.NeutralDistance, _options.SurfaceSearchCap * diagonal);
                if (w.Path.Shorter(p.A, p.B, limit)) continue;
                w.Taken[p.A] = w.Taken[p.B] = stamp;
                result.Add(p);
            }
            result.Sort((p, q) => p.A != q.A ? p.A.CompareTo(q.A) : p.B.CompareTo(q.B));
            return result;
        }
    }
}
