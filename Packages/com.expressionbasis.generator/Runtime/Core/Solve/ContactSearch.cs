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
        readonly int[] _vertices;   // the vertices that may be in a pair, increasing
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
            var list = new List<int>();
            for (int v = 0; v < neutral.Length; v++)
                if (used[v] && (only == null || only[v])) list.Add(v);
            _vertices = list.ToArray();
            _piece = options.AcrossPieces ? null : MeshAdjacency.Pieces(neutral.Length, triangles, null, out _);
            _edges = new EdgeLists(neutral.Length, triangles);
        }

        /// <summary>One thread's working memory, reused from shape to shape.</summary>
        public sealed class Worker
        {
            internal double[] X, Y, Z, DX, DY, DZ, Motion;
            internal int[] Members;
            internal readonly MotionGrid Grid = new MotionGrid(), FineGrid = new MotionGrid();
            internal readonly SurfacePath Path;
            internal readonly int[] Taken;
            internal int Stamp;
            internal readonly List<ContactPair> Candidates = new List<ContactPair>();
            internal readonly int[] Group = new int[64];
            internal readonly int[] Visited = new int[27];

            internal Worker(ContactSearch search)
            {
                int m = search._vertices.Length;
                X = new double[m]; Y = new double[m]; Z = new double[m];
                DX = new double[m]; DY = new double[m]; DZ = new double[m];
                Motion = new double[m];
                Members = new int[m];
                Path = new SurfacePath(search._neutral, search._edges);
                Taken = new int[search._neutral.Length];
            }
        }

        public Worker NewWorker() => new Worker(this);

        public List<ContactPair> Find(Vec3[] shape, double diagonal) => Find(shape, diagonal, NewWorker());

        public List<ContactPair> Find(Vec3[] shape, double diagonal, Worker w)
        {
            var result = new List<ContactPair>();
            int m = _vertices.Length;
            if (m == 0 || !(diagonal > 0)) return result;
            double apart = _options.MinNeutralGap * diagonal;
            double touch = _options.ContactTolerance * diagonal;
            double moved = _options.MovedTolerance * diagonal;
            double ratio = _options.MaxGapRatio;
            // Bounds that prune the search without changing its result. With m the distance a
            // vertex moves and δ its displacement, d0 − d1 ≤ |δ_a − δ_b| ≤ m_a + m_b; a pair has
            // d1 ≤ ratio·d0 and d0 > apart, so |δ_a − δ_b| ≥ (1 − ratio) d0 > (1 − ratio) apart:
            // two buckets whose displacements differ by no more than that hold no pair between
            // them (a rigidly moving region has none); the vertex that moves more (the pair's a)
            // moves more than ½ (1 − ratio) apart, and its partner lies within
            // 2 ratio / (1 − ratio) · m_a of it in the shape. Each pair is looked at once, from its a.
            double mustMove = Math.Max(moved, 0.5 * (1 - ratio) * apart);
            double reach = ratio < 1 ? 2 * ratio / (1 - ratio) : double.PositiveInfinity;
            double differ = ratio < 1 ? (1 - ratio) * apart : 0;
            double differ2 = differ * differ;

            double[] x = w.X, y = w.Y, z = w.Z, dx = w.DX, dy = w.DY, dz = w.DZ, motion = w.Motion;
            int starts = 0;
            double lx = double.MaxValue, ly = double.MaxValue, lz = double.MaxValue;
            double hx = double.MinValue, hy = double.MinValue, hz = double.MinValue;
            for (int i = 0; i < m; i++)
            {
                int v = _vertices[i];
                var s = shape[v];
                var d = s - _neutral[v];
                x[i] = s.X; y[i] = s.Y; z[i] = s.Z;
                dx[i] = d.X; dy[i] = d.Y; dz[i] = d.Z;
                double mv = d.Length;
                motion[i] = mv;
                if (mv <= mustMove) continue;
                starts++;
                lx = Math.Min(lx, s.X); ly = Math.Min(ly, s.Y); lz = Math.Min(lz, s.Z);
                hx = Math.Max(hx, s.X); hy = Math.Max(hy, s.Y); hz = Math.Max(hz, s.Z);
            }
            if (starts == 0) return result;

            // Partners lie within `touch` of a start: only the vertices in the starts' box, grown
            // by that, go into the grid (a blink's search covers the lids, not the head).
            lx -= touch; ly -= touch; lz -= touch;
            hx += touch; hy += touch; hz += touch;
            int members = 0;
            for (int i = 0; i < m; i++)
                if (x[i] >= lx && y[i] >= ly && z[i] >= lz && x[i] <= hx && y[i] <= hy && z[i] <= hz)
                    w.Members[members++] = i;
            // Two grids: starts whose ball is at most a quarter of `touch` (those that move little:
            // over half of them on the ICT head) search the 27 cells of a grid that fine, the
            // others the 27 cells of one whose cell is `touch`.
            const int Fine = 4;
            double split = reach * Fine > 0 ? touch / (Fine * reach) : double.PositiveInfinity; // motion of a ball of touch / Fine
            bool anyFine = false, anyCoarse = false;
            for (int k = 0; k < members; k++)
            {
                double mv = motion[w.Members[k]];
                if (mv > split) anyCoarse = true;
                else if (mv > mustMove) anyFine = true;
            }
            var candidates = w.Candidates;
            candidates.Clear();
            if (anyCoarse)
            {
                w.Grid.Build(w.Members, members, x, y, z, dx, dy, dz, motion, touch);
                SearchLevel(w, w.Grid, Math.Max(mustMove, split), touch, reach, differ2, apart, ratio);
            }
            if (anyFine)
            {
                w.FineGrid.Build(w.Members, members, x, y, z, dx, dy, dz, motion, touch / Fine);
                SearchLevel(w, w.FineGrid, mustMove, touch, reach, differ2, apart, ratio, below: split);
            }

            // A bucket reached from two of the cells around a start: the same pair twice.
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

        /// <summary>The candidates of the starts of one grid: the points that move more than
        /// <paramref name="above"/> and at most <paramref name="below"/>, grouped by cell.</summary>
        void SearchLevel(Worker w, MotionGrid grid, double above, double touch, double reach, double differ2, double apart, double ratio,
                         double below = double.PositiveInfinity)
        {
            int buckets = grid.Mask + 1;
            for (int b = 0; b < buckets; b++)
            {
                int bs = grid.Start[b], be = grid.Start[b + 1];
                for (int q0 = bs; q0 < be; q0++)
                {
                    if (grid.Motion[q0] <= above) break; // the rest of the bucket moves less
                    if (grid.Motion[q0] > below) continue;
                    // The starts of q0's cell (a bucket can hold several cells), unless an
                    // earlier start of the bucket had that cell.
                    long cx = grid.CX[q0], cy = grid.CY[q0], cz = grid.CZ[q0];
                    bool earlier = false;
                    for (int q = bs; q < q0 && !earlier; q++)
                        earlier = grid.Motion[q] <= below && grid.CX[q] == cx && grid.CY[q] == cy && grid.CZ[q] == cz; // q moves more: a start too
                    if (earlier) continue;
                    SearchCell(w, grid, q0, be, cx, cy, cz, above, below, touch, reach, differ2, apart, ratio);
                }
            }
        }

        /// <summary>The candidates of the starts in one cell (from grid point q0 to the end of its
        /// bucket): the buckets of the 27 cells around it, less those that cannot hold a partner
        /// (every point moves more than every start, or the displacements differ too little).</summary>
        void SearchCell(Worker w, MotionGrid g, int q0, int bucketEnd, long cx, long cy, long cz,
                        double above, double below, double touch, double reach, double differ2, double apart, double ratio)
        {
            int count = 0;
            double lx = double.MaxValue, ly = double.MaxValue, lz = double.MaxValue;
            double hx = double.MinValue, hy = double.MinValue, hz = double.MinValue, most = 0;
            var group = w.Group;
            for (int q = q0; q < bucketEnd; q++)
            {
                if (g.Motion[q] <= above) break; // the rest of the bucket moves less
                if (g.Motion[q] > below) continue;
                if (g.CX[q] != cx || g.CY[q] != cy || g.CZ[q] != cz) continue;
                if (count == group.Length) { SearchGroup(w, g, group, count, lx, ly, lz, hx, hy, hz, most, cx, cy, cz, touch, reach, differ2, apart, ratio); count = 0; lx = ly = lz = double.MaxValue; hx = hy = hz = double.MinValue; most = 0; }
                group[count++] = q;
                lx = Math.Min(lx, g.DX[q]); hx = Math.Max(hx, g.DX[q]);
                ly = Math.Min(ly, g.DY[q]); hy = Math.Max(hy, g.DY[q]);
                lz = Math.Min(lz, g.DZ[q]); hz = Math.Max(hz, g.DZ[q]);
                most = Math.Max(most, g.Motion[q]);
            }
            if (count > 0) SearchGroup(w, g, group, count, lx, ly, lz, hx, hy, hz, most, cx, cy, cz, touch, reach, differ2, apart, ratio);
        }

        void SearchGroup(Worker w, MotionGrid g, int[] group, int count, double lx, double ly, double lz, double hx, double hy, double hz, double most,
                         long cx, long cy, long cz, double touch, double reach, double differ2, double apart, double ratio)
        {
            // Locals, not the grid's fields, in the loops below: the JIT keeps them in registers.
            double[] X = g.X, Y = g.Y, Z = g.Z, DX = g.DX, DY = g.DY, DZ = g.DZ, motion = g.Motion, box = g.Box;
            int[] index = g.Index, start = g.Start, vertices = _vertices, piece = _piece;
            var neutral = _neutral;
            var candidates = w.Candidates;
            var visitedBuckets = w.Visited;
            double cell = 1 / g.InverseCell;
            int visited = 0;
            for (long i = cx - 1; i <= cx + 1; i++)
            for (long j = cy - 1; j <= cy + 1; j++)
            for (long k = cz - 1; k <= cz + 1; k++)
            {
                int b = g.Bucket(i, j, k);
                int s = start[b], e = start[b + 1];
                if (s == e || g.LeastMotion[b] > most) continue;
                bool seen = false;
                for (int t = 0; t < visited && !seen; t++) seen = visitedBuckets[t] == b;
                if (seen) continue;
                visitedBuckets[visited++] = b;
                double ex = Math.Max(hx - box[6 * b], box[6 * b + 3] - lx);
                double ey = Math.Max(hy - box[6 * b + 1], box[6 * b + 4] - ly);
                double ez = Math.Max(hz - box[6 * b + 2], box[6 * b + 5] - lz);
                if (ex * ex + ey * ey + ez * ez <= differ2) continue; // no pair: they move alike
                // The cell (i, j, k): a start farther from it than its radius has no partner there
                // (unless the bucket also holds another cell: then every start looks).
                bool oneCell = g.CX[s] == i && g.CY[s] == j && g.CZ[s] == k && g.CX[e - 1] == i && g.CY[e - 1] == j && g.CZ[e - 1] == k;
                double x0 = i * cell, y0 = j * cell, z0 = k * cell;
                for (int t = 0; t < count; t++)
                {
                    int qa = group[t];
                    double ma = motion[qa];
                    double radius = Math.Min(touch, reach * ma), r2 = radius * radius;
                    double ax = X[qa], ay = Y[qa], az = Z[qa];
                    if (oneCell)
                    {
                        double ox = Math.Max(0, Math.Max(x0 - ax, ax - (x0 + cell)));
                        double oy = Math.Max(0, Math.Max(y0 - ay, ay - (y0 + cell)));
                        double oz = Math.Max(0, Math.Max(z0 - az, az - (z0 + cell)));
                        if (ox * ox + oy * oy + oz * oz > r2 * (1 + 1e-12)) continue;
                    }
                    double adx = DX[qa], ady = DY[qa], adz = DZ[qa];
                    int ia = index[qa];
                    int a = vertices[ia];
                    int first = s;
                    while (first < e && motion[first] > ma) first++; // those move more: looked at from them
                    for (int qb = first; qb < e; qb++)
                    {
                        double ux = X[qb] - ax, uy = Y[qb] - ay, uz = Z[qb] - az;
                        double dist2 = ux * ux + uy * uy + uz * uz;
                        if (dist2 > r2) continue;
                        int ib = index[qb];
                        if (ib == ia || (motion[qb] == ma && ib < ia)) continue; // itself, or looked at from b
                        double vx = DX[qb] - adx, vy = DY[qb] - ady, vz = DZ[qb] - adz;
                        if (vx * vx + vy * vy + vz * vz <= differ2) continue; // they move alike: no gap closed
                        int bv = vertices[ib];
                        if (piece != null && piece[a] != piece[bv]) continue;
                        double d1 = Math.Sqrt(dist2);
                        if (d1 > touch) continue;
                        double d0 = (neutral[a] - neutral[bv]).Length;
                        if (!(d0 > apart) || d1 > ratio * d0) continue;
                        candidates.Add(new ContactPair(Math.Min(a, bv), Math.Max(a, bv), d0, d1));
                    }
                }
            }
        }
    }
}
