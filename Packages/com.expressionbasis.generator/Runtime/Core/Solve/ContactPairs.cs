using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>Two source vertices that a source shape brings together although they are apart
    /// in the neutral (the upper and lower eyelid in a blink, the lips in mouthClose).</summary>
    public readonly struct ContactPair
    {
        public readonly int A, B;
        /// <summary>|x_a − x_b| in the source neutral and in the shape.</summary>
        public readonly double NeutralDistance, ShapeDistance;

        public ContactPair(int a, int b, double neutralDistance, double shapeDistance)
        {
            A = a; B = b; NeutralDistance = neutralDistance; ShapeDistance = shapeDistance;
        }

        /// <summary>How much of the neutral gap the shape closes: 1 − shape / neutral distance.</summary>
        public double Closure => NeutralDistance > 0 ? 1 - ShapeDistance / NeutralDistance : 0;
    }

    /// <summary>
    /// Finds the contact pairs of one source shape. The rule: vertices a and b with
    /// |x_a − x_b| in the neutral above <see cref="ClosureOptions.MinNeutralGap"/> × diagonal (apart),
    /// and in the shape at most <see cref="ClosureOptions.MaxGapRatio"/> × their neutral distance and at
    /// most <see cref="ClosureOptions.ContactTolerance"/> × diagonal (touching), where at least one of
    /// them moves, found with a hash grid over the shape's positions; and on two surfaces rather
    /// than one surface compressed: the shortest path along the neutral's edges from a to b is
    /// at least <see cref="ClosureOptions.MinSurfaceRatio"/> × their neutral distance, the distance
    /// capped at <see cref="ClosureOptions.SurfaceSearchCap"/> × diagonal so that the search stays
    /// local (or there is no path: two pieces). Vertex normals do not tell the two apart on a face: the ICT eyelids'
    /// margins, which meet in a blink, face the same way (dot up to 0.9). Both vertices are in the
    /// same connected piece unless <see cref="ClosureOptions.AcrossPieces"/>: the ICT head's layers
    /// (lashes, eye occlusion, lacrimal fluid) lie close over the face and would count by the
    /// thousand, while lids and lips are each one piece with the face. Each vertex is in at most
    /// one pair: the candidates are taken greedily, smallest ratio of shape to neutral distance first.
    /// </summary>
    public static class ContactPairs
    {
        /// <summary>The contact pairs of one shape (for many shapes of one neutral, make one
        /// <see cref="ContactSearch"/> and call its <see cref="ContactSearch.Find"/>).</summary>
        public static List<ContactPair> Find(Vec3[] neutral, Vec3[] shape, int[] triangles, ClosureOptions options, double diagonal) =>
            new ContactSearch(neutral, triangles, options).Find(shape, diagonal);

        internal static List<int>[] VertexNeighbours(int n, int[] triangles)
        {
            var lists = new List<int>[n];
            for (int v = 0; v < n; v++) lists[v] = new List<int>(6);
            for (int t = 0; t + 2 < triangles.Length; t += 3)
                for (int k = 0; k < 3; k++)
                {
                    int i = triangles[t + k], j = triangles[t + (k + 1) % 3];
                    if (!lists[i].Contains(j)) lists[i].Add(j);
                    if (!lists[j].Contains(i)) lists[j].Add(i);
                }
            return lists;
        }

        /// <summary>Whether a path along the mesh's edges from a to b is shorter than
        /// <paramref name="limit"/>: A* with the straight-line distance to b as the estimate, so
        /// only the ellipsoid of paths under the limit is searched.</summary>
        internal static bool SurfacePathShorter(Vec3[] p, List<int>[] neighbours, int a, int b, double limit)
        {
            var g = new Dictionary<int, double> { [a] = 0 };
            var heap = new List<(double f, int v)> { ((p[a] - p[b]).Length, a) };
            while (heap.Count > 0)
            {
                var (f, v) = heap[0];
                var last = heap[heap.Count - 1];
                heap.RemoveAt(heap.Count - 1);
                if (heap.Count > 0)
                {
                    int i = 0;
                    while (true)
                    {
                        int l = 2 * i + 1, r = l + 1, m = i;
                        double fm = last.f;
                        if (l < heap.Count && heap[l].f < fm) { m = l; fm = heap[l].f; }
                        if (r < heap.Count && heap[r].f < fm) m = r;
                        if (m == i) break;
                        heap[i] = heap[m];
                        i = m;
                    }
                    heap[i] = last;
                }
                if (v == b) return true;
                double gv = g[v];
                if (f > gv + (p[v] - p[b]).Length + 1e-12 * limit) continue; // a stale entry
                foreach (int w in neighbours[v])
                {
                    double gw = gv + (p[v] - p[w]).Length;
                    double fw = gw + (p[w] - p[b]).Length;
                    if (fw >= limit) continue;
                    if (g.TryGetValue(w, out double old) && old <= gw) continue;
                    g[w] = gw;
                    heap.Add((fw, w));
                    int k = heap.Count - 1;
                    while (k > 0)
                    {
                        int parent = (k - 1) / 2;
                        if (heap[parent].f <= fw) break;
                        heap[k] = heap[parent];
                        k = parent;
                    }
                    heap[k] = (fw, w);
                }
            }
            return false;
        }
    }

    /// <summary>What <see cref="ContactPairs"/> needs of the neutral mesh, worked out once for all
    /// of its shapes (which vertices triangles use, the pieces, the edge neighbours); then
    /// <see cref="Find"/> per shape, safe to call from several threads at once.</summary>
    public sealed class ContactSearch
    {
        readonly Vec3[] neutral;
        readonly int[] triangles;
        readonly ClosureOptions options;
        readonly bool[] used;
        readonly int[] piece;
        readonly Lazy<List<int>[]> neighbourLists;

        public ContactSearch(Vec3[] neutral, int[] triangles, ClosureOptions options)
        {
            this.neutral = neutral;
            this.triangles = triangles;
            this.options = options;
            used = new bool[neutral.Length];
            foreach (int t in triangles) used[t] = true;
            piece = options.AcrossPieces ? null : MeshAdjacency.Pieces(neutral.Length, triangles, null, out _);
            neighbourLists = new Lazy<List<int>[]>(() => ContactPairs.VertexNeighbours(neutral.Length, triangles));
        }

        /// <param name="only">Vertices that may be in a pair (null: all): closure passes the source
        /// vertices that are transferred, as a pair with any other has no place on the target.</param>
        public List<ContactPair> Find(Vec3[] shape, double diagonal, bool[] only = null)
        {
            var result = new List<ContactPair>();
            int n = neutral.Length;
            if (n == 0 || !(diagonal > 0)) return result;
            double apart = options.MinNeutralGap * diagonal;
            double touch = options.ContactTolerance * diagonal;
            double moved = options.MovedTolerance * diagonal;
            double ratio = options.MaxGapRatio;
            // Bounds that prune the search without changing its result. With m the distance a
            // vertex moves, d0 − d1 ≤ m_a + m_b; a pair has d1 ≤ ratio·d0 and d0 > apart, so
            // (1 − ratio) d0 ≤ m_a + m_b: the vertex that moves more (the pair's a) moves more than
            // ½ (1 − ratio) apart, and its partner lies within 2 ratio / (1 − ratio) · m_a of it in
            // the shape. Each pair is looked at once, from its a; small movers search a small ball.
            double mustMove = Math.Max(moved, 0.5 * (1 - ratio) * apart);
            double reach = ratio < 1 ? 2 * ratio / (1 - ratio) : double.PositiveInfinity;
            var motion = new double[n];
            var starts = new List<int>();
            var used = this.used;
            if (only != null)
            {
                used = (bool[])used.Clone();
                for (int v = 0; v < n; v++) used[v] &= only[v];
            }
            for (int v = 0; v < n; v++)
            {
                if (!used[v]) continue;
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
            var inBox = new bool[n];
            for (int v = 0; v < n; v++)
            {
                var p = shape[v];
                inBox[v] = used[v] && p.X >= low.X && p.Y >= low.Y && p.Z >= low.Z && p.X <= high.X && p.Y <= high.Y && p.Z <= high.Z;
            }
            const int Fine = 4;
            bool needFine = false, needCoarse = false;
            foreach (int a in starts)
                if (reach * motion[a] <= touch / Fine) needFine = true;
                else needCoarse = true;
            var coarse = needCoarse ? new PointGrid(shape, inBox, touch) : null;
            var fine = needFine ? new PointGrid(shape, inBox, touch / Fine) : null;
            var candidates = new List<ContactPair>();
            var near = new List<int>();
            foreach (int a in starts)
            {
                near.Clear();
                double radius = Math.Min(touch, reach * motion[a]);
                (radius <= touch / Fine ? fine : coarse).Within(shape[a], radius, near);
                foreach (int b in near)
                {
                    if (b == a || (piece != null && piece[a] != piece[b])) continue;
                    if (motion[b] > motion[a] || (motion[b] == motion[a] && b < a)) continue; // looked at from b
                    double d1 = (shape[a] - shape[b]).Length;
                    if (d1 > touch) continue;
                    double d0 = (neutral[a] - neutral[b]).Length;
                    if (!(d0 > apart) || d1 > ratio * d0) continue;
                    candidates.Add(new ContactPair(Math.Min(a, b), Math.Max(a, b), d0, d1));
                }
            }
            // A bucket can hold two of the 27 cells around a vertex: the same pair twice.
            candidates.Sort((p, q) => p.A != q.A ? p.A.CompareTo(q.A) : p.B.CompareTo(q.B));
            int kept = 0;
            for (int i = 0; i < candidates.Count; i++)
                if (kept == 0 || candidates[i].A != candidates[kept - 1].A || candidates[i].B != candidates[kept - 1].B)
                    candidates[kept++] = candidates[i];
            candidates.RemoveRange(kept, candidates.Count - kept);
            candidates.Sort((p, q) => (p.ShapeDistance / p.NeutralDistance).CompareTo(q.ShapeDistance / q.NeutralDistance));
            var taken = new bool[n];
            foreach (var p in candidates)
            {
                if (taken[p.A] || taken[p.B]) continue;
                var neighbours = neighbourLists.Value;
                double limit = options.MinSurfaceRatio * Math.Min(p.NeutralDistance, options.SurfaceSearchCap * diagonal);
                if (ContactPairs.SurfacePathShorter(neutral, neighbours, p.A, p.B, limit)) continue;
                taken[p.A] = taken[p.B] = true;
                result.Add(p);
            }
            result.Sort((p, q) => p.A != q.A ? p.A.CompareTo(q.A) : p.B.CompareTo(q.B));
            return result;
        }
    }
}
