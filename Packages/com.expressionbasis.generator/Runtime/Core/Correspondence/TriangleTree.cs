using System;
using System.Threading.Tasks;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>Where a query landed on the surface.</summary>
    public struct SurfacePoint
    {
        public int Triangle;
        public Vec3 Point;
        /// <summary>Barycentric weights of the triangle's three vertices.</summary>
        public double U, V, W;
        public double Distance;
        public bool Found => Triangle >= 0;
    }

    /// <summary>
    /// A bounding-volume hierarchy over a mesh's triangles for closest-point queries on the
    /// surface, optionally only among triangles whose normal lies within 90° of a given direction
    /// (so the upper lip does not snap to the lower one). Branch and bound: a box is opened only if
    /// it could hold a point nearer than the best so far.
    /// </summary>
    public sealed class TriangleTree
    {
        readonly Vec3[] _p;
        readonly int[] _tri;
        readonly Vec3[] _normal; // unit normals; zero for degenerate triangles
        readonly int[] _order;   // triangle ids, permuted so each node covers a contiguous range
        // For the queries, by place in _order: the nodes as an array (in depth-first order, each
        // left child right after its parent), each leaf triangle's corners and normal side by
        // side, so that a query reads contiguous memory and allocates nothing.
        readonly Node[] _nodes;
        readonly Vec3[] _corner; // 3 per place
        readonly Vec3[] _placeNormal;
        readonly double[] _planeSlack; // per place: PlaneSlack's σ², how far the plane test may be off per unit of distance to the first corner
        double _extent;                // the largest |coordinate| of the corners (the rounding of positions)
        readonly int _depth;

        const int LeafSize = 8;
        /// <summary>Subtrees at least this large build their two halves on two cores.</summary>
        const int ParallelBuild = 8192;

        struct Node
        {
            public Vec3 Min, Max;
            public int Start, Count; // leaf range in _order
            public int Left, Right;  // children, −1 for a leaf
            // The cone of the node's triangle normals (ConeTest): a query with a normal q skips the
            // node when dot(ConeAxis, q̂) < ConeLimit, every triangle in it facing away from q.
            public Vec3 ConeAxis;
            public double ConeLimit;
        }

        public TriangleTree(Vec3[] positions, int[] triangles, bool[] use = null)
        {
            _p = positions;
            _tri = triangles;
            int m = triangles.Length / 3;
            _normal = new Vec3[m];
            var centroid = new Vec3[m];
            int used = 0;
            for (int t = 0; t < m; t++)
            {
                var a = positions[triangles[3 * t]];
                var b = positions[triangles[3 * t + 1]];
                var c = positions[triangles[3 * t + 2]];
                _normal[t] = Vec3.Cross(b - a, c - a).Normalized();
                centroid[t] = (a + b + c) / 3;
                if (use == null || use[t]) used++;
            }
            _order = new int[used];
            for (int t = 0, i = 0; t < m; t++) if (use == null || use[t]) _order[i++] = t;
            // The shape of the tree depends on the count alone (median splits), so every node's
            // place is known before it is built, and the halves can be built side by side.
            _nodes = new Node[_order.Length > 0 ? NodeCount(_order.Length) : 0];
            if (_order.Length > 0) _depth = Build(0, _order.Length, 0, 1, centroid, new double[_order.Length], new Vec3[_nodes.Length]);
            _corner = new Vec3[3 * _order.Length];
            _placeNormal = new Vec3[_order.Length];
            _planeSlack = new double[_order.Length];
            for (int i = 0; i < _order.Length; i++)
            {
                int t = _order[i];
                for (int k = 0; k < 3; k++) _corner[3 * i + k] = positions[triangles[3 * t + k]];
                _placeNormal[i] = _normal[t];
                _planeSlack[i] = PlaneSlack(_corner[3 * i], _corner[3 * i + 1], _corner[3 * i + 2]);
                for (int k = 0; k < 3; k++) _extent = Math.Max(_extent, MaxAbs(_corner[3 * i + k]));
            }
        }

        /// <summary>
        /// The same tree over the same triangles at new <paramref name="positions"/> (an expression
        /// of the mesh the tree was built on, no vertex farther than <paramref name="moved"/> from
        /// where it was), for queries whose balls lie inside the box [<paramref name="low"/>,
        /// <paramref name="high"/>]: the nodes keep their triangles and only their boxes are
        /// recomputed, bottom-up, so it costs a pass over the triangles and no sorting; a subtree
        /// whose old box, grown by <paramref name="moved"/>, misses the query box cannot hold a
        /// point a query finds, and is left out without reading its triangles. The queries find
        /// the same closest points as in a tree built anew, save which of two triangles at exactly
        /// the same distance is returned.
        /// </summary>
        /// <param name="recycle">A tree refitted from this one before and no longer used, or null:
        /// its arrays are taken over (it must not be queried again), so that refitting once per
        /// shape allocates nothing (a whole head's skin is megabytes of corners).</param>
        public TriangleTree Refit(Vec3[] positions, Vec3 low, Vec3 high, double moved, TriangleTree recycle = null) =>
            new TriangleTree(this, positions, low, high, moved, recycle != null && recycle._order == _order ? recycle : null);

        TriangleTree(TriangleTree built, Vec3[] positions, Vec3 low, Vec3 high, double moved, TriangleTree recycle)
        {
            if (positions.Length < built._p.Length) throw new ArgumentException("fewer positions than the tree's mesh has vertices", nameof(positions));
            _p = positions;
            _tri = built._tri;
            _order = built._order;
            _depth = built._depth;
            // A recycled tree's arrays hold another shape's values; a leaf left out keeps them, but
            // its box is empty and no query reads it.
            _normal = recycle?._normal ?? new Vec3[_tri.Length / 3];
            _corner = recycle?._corner ?? new Vec3[3 * _order.Length];
            _placeNormal = recycle?._placeNormal ?? new Vec3[_order.Length];
            _planeSlack = recycle?._planeSlack ?? new double[_order.Length];
            _nodes = recycle?._nodes ?? new Node[built._nodes.Length];
            Array.Copy(built._nodes, _nodes, _nodes.Length);
            // The cones of the built tree's normals no longer hold: none is kept (a query with a
            // normal opens more nodes here, and finds the same point). Closure's check, the one
            // user, asks without a normal.
            for (int k = 0; k < _nodes.Length; k++) { _nodes[k].ConeAxis = Vec3.Zero; _nodes[k].ConeLimit = double.NegativeInfinity; }
            if (_nodes.Length > 0) Refit(0, low - new Vec3(moved, moved, moved), high + new Vec3(moved, moved, moved));
        }

        /// <summary>Node k's box at the new positions, its subtree's first; an empty box (never
        /// opened) where its old box misses [low, high] (the query box grown by the largest move).</summary>
        void Refit(int k, Vec3 low, Vec3 high)
        {
            ref var node = ref _nodes[k];
            if (node.Max.X < low.X || node.Max.Y < low.Y || node.Max.Z < low.Z || node.Min.X > high.X || node.Min.Y > high.Y || node.Min.Z > high.Z)
            {
                node.Min = new Vec3(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity);
                node.Max = -node.Min;
                return;
            }
            if (node.Left >= 0)
            {
                Refit(node.Left, low, high);
                Refit(node.Right, low, high);
                node.Min = Vec3.Min(_nodes[node.Left].Min, _nodes[node.Right].Min);
                node.Max = Vec3.Max(_nodes[node.Left].Max, _nodes[node.Right].Max);
                return;
            }
            Vec3 lo = new Vec3(double.MaxValue, double.MaxValue, double.MaxValue), hi = -lo;
            for (int i = node.Start; i < node.Start + node.Count; i++)
            {
                int t = _order[i];
                Vec3 a = _p[_tri[3 * t]], b = _p[_tri[3 * t + 1]], c = _p[_tri[3 * t + 2]];
                _corner[3 * i] = a;
                _corner[3 * i + 1] = b;
                _corner[3 * i + 2] = c;
                _placeNormal[i] = _normal[t] = Vec3.Cross(b - a, c - a).Normalized();
                _planeSlack[i] = PlaneSlack(a, b, c);
                _extent = Math.Max(_extent, Math.Max(MaxAbs(a), Math.Max(MaxAbs(b), MaxAbs(c))));
                lo = Vec3.Min(lo, Vec3.Min(a, Vec3.Min(b, c)));
                hi = Vec3.Max(hi, Vec3.Max(a, Vec3.Max(b, c)));
            }
            node.Min = lo;
            node.Max = hi;
        }

        static int NodeCount(int count) => count <= LeafSize ? 1 : 1 + NodeCount(count / 2) + NodeCount(count - count / 2);

        public Vec3 Normal(int triangle) => _normal[triangle];

        /// <summary>Builds the node over _order[start, start + count) at <paramref name="index"/>, its
        /// subtree after it; returns the depth of its subtree counted from <paramref name="level"/>
        /// (the node's own level). <paramref name="key"/> is scratch, by place in _order.</summary>
        int Build(int start, int count, int index, int level, Vec3[] centroid, double[] key, Vec3[] normalSums)
        {
            var node = new Node { Start = start, Count = count, Left = -1, Right = -1 };
            Vec3 lo = new Vec3(double.MaxValue, double.MaxValue, double.MaxValue), hi = -lo;
            Vec3 clo = lo, chi = hi;
            for (int i = start; i < start + count; i++)
            {
                int t = _order[i];
                for (int k = 0; k < 3; k++)
                {
                    var q = _p[_tri[3 * t + k]];
                    lo = Vec3.Min(lo, q);
                    hi = Vec3.Max(hi, q);
                }
                clo = Vec3.Min(clo, centroid[t]);
                chi = Vec3.Max(chi, centroid[t]);
            }
            node.Min = lo;
            node.Max = hi;
            if (count <= LeafSize)
            {
                normalSums[index] = NormalSum(start, count);
                (node.ConeAxis, node.ConeLimit) = ConeTest(start, count, normalSums[index]);
                _nodes[index] = node;
                return level;
            }
            // Split at the median of the widest axis of the centroids (by key: a comparison
            // delegate per step cost most of the build). Only the median's place matters to the
            // halves, each ordered anew by its own split, so a selection does (linear, where a sort
            // is n log n at every level); the last split above the leaves sorts, so that a leaf's
            // triangles keep the order a sort gives (which of two triangles exactly as near a
            // query finds first).
            var extent = chi - clo;
            int axis = extent.X >= extent.Y && extent.X >= extent.Z ? 0 : extent.Y >= extent.Z ? 1 : 2;
            for (int i = start; i < start + count; i++) key[i] = centroid[_order[i]][axis];
            int half = count / 2;
            if (count <= 2 * LeafSize) Array.Sort(key, _order, start, count);
            else SelectMedian(key, _order, start, start + count - 1, start + half);
            node.Left = index + 1;
            node.Right = index + 1 + NodeCount(half);
            _nodes[index] = node;
            int left = 0, right = 0;
            if (count >= ParallelBuild)
                Parallel.Invoke(() => left = Build(start, half, node.Left, level + 1, centroid, key, normalSums),
                                () => right = Build(start + half, count - half, node.Right, level + 1, centroid, key, normalSums));
            else
            {
                left = Build(start, half, node.Left, level + 1, centroid, key, normalSums);
                right = Build(start + half, count - half, node.Right, level + 1, centroid, key, normalSums);
            }
            // The sum from the children's (no pass for it); the cone's angle over the node's own triangles.
            normalSums[index] = normalSums[node.Left] + normalSums[node.Right];
            (_nodes[index].ConeAxis, _nodes[index].ConeLimit) = ConeTest(start, count, normalSums[index]);
            return Math.Max(left, right);
        }

        /// <summary>
        /// Reorders key[left..right] (and item with it) so that key[nth] is the value a sort would
        /// put there, none before it larger and none after it smaller (Hoare's selection, the
        /// pivot the median of three).
        /// </summary>
        static void SelectMedian(double[] key, int[] item, int left, int right, int nth)
        {
            void Swap(int a, int b)
            {
                (key[a], key[b]) = (key[b], key[a]);
                (item[a], item[b]) = (item[b], item[a]);
            }
            while (right > left)
            {
                int mid = left + (right - left) / 2;
                if (key[mid] < key[left]) Swap(left, mid);
                if (key[right] < key[left]) Swap(left, right);
                if (key[right] < key[mid]) Swap(mid, right);
                double pivot = key[mid];
                int i = left, j = right;
                while (i <= j)
                {
                    while (key[i] < pivot) i++;
                    while (key[j] > pivot) j--;
                    if (i <= j) { Swap(i, j); i++; j--; }
                }
                // Now key[left..j] ≤ pivot ≤ key[i..right], and any place between holds the pivot.
                if (nth <= j) right = j;
                else if (nth >= i) left = i;
                else return;
            }
        }

        /// <summary>
        /// The cone that holds the unit normals of the node's triangles, _order[start, start + count),
        /// around the direction of their sum <paramref name="sum"/>, as the node's test: (axis, limit),
        /// the node skipped by a query with normal q when dot(axis, q̂) &lt; limit. Why: near lips,
        /// eyelids and the inside of the mouth most nearby triangles face away from a query's normal
        /// (the marker suggestion's ICP tested about 25 triangles per query and rejected about 280 by
        /// their normal); a node whose cone (half-angle α, cos α the least dot of a normal with the
        /// axis) lies wholly beyond 90° of q holds no triangle the filter accepts — every normal m in
        /// it makes an angle over 90° with q when angle(axis, q) &gt; 90° + α, that is
        /// dot(axis, q̂) &lt; −sin α — so the query skips it and finds the same closest point with
        /// fewer nodes opened. Degenerate triangles (zero normal) are rejected by any filter, so they
        /// widen no cone, and a node of only those is skipped by every filtered query. The margin
        /// covers rounding and only makes the test skip less.
        /// </summary>
        (Vec3 axis, double limit) ConeTest(int start, int count, Vec3 sum)
        {
            var axis = sum.Normalized();
            bool any = false;
            double least = 1;
            for (int i = start; i < start + count; i++)
            {
                var n = _normal[_order[i]];
                if (!(n.LengthSquared > 0) || !n.IsFinite) continue;
                any = true;
                least = Math.Min(least, Vec3.Dot(axis, n));
            }
            if (!any) return (Vec3.Zero, double.PositiveInfinity);
            if (!(least > ConeMargin) || !axis.IsFinite || !(axis.LengthSquared > 0)) return (Vec3.Zero, double.NegativeInfinity); // 90° or more: never skipped
            return (axis, -Math.Sqrt(Math.Max(0, 1 - least * least)) - ConeMargin);
        }

        const double ConeMargin = 1e-6;

        /// <summary>The sum of the unit normals of _order[start, start + count) (zero ones, degenerate triangles, add nothing).</summary>
        Vec3 NormalSum(int start, int count)
        {
            var sum = Vec3.Zero;
            for (int i = start; i < start + count; i++)
            {
                var n = _normal[_order[i]];
                if (n.IsFinite) sum += n;
            }
            return sum;
        }

        /// <summary>
        /// The closest surface point to <paramref name="query"/> no farther than
        /// <paramref name="maxDistance"/>, among triangles whose normal makes an angle under 90°
        /// with <paramref name="normal"/> (pass a zero vector to accept any).
        /// </summary>
        public SurfacePoint Closest(Vec3 query, Vec3 normal, double maxDistance = double.PositiveInfinity) =>
            Closest(query, normal, maxDistance, null, null);

        /// <summary>
        /// <see cref="Closest(Vec3, Vec3, double)"/> started from a guess: <paramref name="hint"/>, a
        /// triangle near the answer (the one this query point found last round of an ICP, where
        /// it moved little), or −1 for none. The search starts at the hint's leaf and climbs: the
        /// leaf's triangles bound it at once, and on the way up to the root each sibling subtree
        /// whose box is nearer than the best so far is searched (most are not), instead of a path
        /// of boxes from the root down (the marker suggestion's registrations: their phase 1.8-1.9 s
        /// against 1.8-2.2 s, within the bench machine's noise). Every triangle that could be nearer is tested, so the
        /// closest point and its distance are those found without a hint; of two triangles at
        /// exactly that distance (the point on an edge they share) either may be returned.
        /// </summary>
        public SurfacePoint Closest(Vec3 query, Vec3 normal, int hint)
        {
            if (hint < 0 || hint >= _normal.Length || _nodes.Length == 0) return Closest(query, normal, double.PositiveInfinity, null, null);
            var up = Upward();
            int place = up.PlaceOf[hint];
            if (place < 0) return Closest(query, normal, double.PositiveInfinity, null, null);
            var q = new Query(this, query, normal, null, null);
            var best = new SurfacePoint { Triangle = -1, Distance = double.PositiveInfinity };
            double best2 = double.PositiveInfinity;
            int node = up.LeafOf[place];
            Search(node, in q, ref best, ref best2);
            while (node != 0)
            {
                int parent = up.Parent[node];
                int sibling = _nodes[parent].Left == node ? _nodes[parent].Right : _nodes[parent].Left;
                Search(sibling, in q, ref best, ref best2); // returns at once where the sibling's box is no nearer
                node = parent;
            }
            return best;
        }

        /// <summary>What a search from a leaf upwards needs: each node's parent, each triangle's place
        /// in the leaves' order (−1: not in the tree) and each place's leaf; made on first use.</summary>
        sealed class UpwardLinks
        {
            public int[] Parent, PlaceOf, LeafOf;
        }

        UpwardLinks _upward;

        UpwardLinks Upward()
        {
            var links = System.Threading.Volatile.Read(ref _upward);
            if (links != null) return links;
            links = new UpwardLinks
            {
                Parent = new int[_nodes.Length],
                PlaceOf = new int[_normal.Length],
                LeafOf = new int[_order.Length],
            };
            links.Parent[0] = -1;
            for (int k = 0; k < _nodes.Length; k++)
            {
                ref readonly Node n = ref _nodes[k];
                if (n.Left >= 0) { links.Parent[n.Left] = k; links.Parent[n.Right] = k; }
                else for (int i = n.Start; i < n.Start + n.Count; i++) links.LeafOf[i] = k;
            }
            for (int t = 0; t < links.PlaceOf.Length; t++) links.PlaceOf[t] = -1;
            for (int i = 0; i < _order.Length; i++) links.PlaceOf[_order[i]] = i;
            // Made twice at worst (two threads at once): the same arrays either way.
            System.Threading.Interlocked.CompareExchange(ref _upward, links, null);
            return _upward;
        }

        /// <summary>
        /// Whether some triangle lies nearer than <paramref name="radius"/> to <paramref name="query"/>
        /// (any normal): the same as <c>Closest(query, Vec3.Zero, radius).Found</c>, but it stops at
        /// the first such triangle instead of looking on for the nearest.
        /// </summary>
        public bool AnyWithin(Vec3 query, double radius)
        {
            if (_nodes.Length == 0) return false;
            double r2 = radius * radius;
            Span<int> stack = stackalloc int[_depth + 1];
            int top = 0;
            if (BoxDistanceSquared(query, _nodes[0].Min, _nodes[0].Max) < r2) stack[top++] = 0;
            var nodes = _nodes;
            while (top > 0)
            {
                ref readonly Node node = ref nodes[stack[--top]];
                if (node.Left < 0)
                {
                    for (int i = node.Start, end = node.Start + node.Count; i < end; i++)
                    {
                        var q = ClosestPointOnTriangle.Find(query, _corner[3 * i], _corner[3 * i + 1], _corner[3 * i + 2], out _, out _, out _);
                        if ((q - query).LengthSquared < r2) return true;
                    }
                    continue;
                }
                double dl = BoxDistanceSquared(query, nodes[node.Left].Min, nodes[node.Left].Max);
                double dr = BoxDistanceSquared(query, nodes[node.Right].Min, nodes[node.Right].Max);
                // The nearer child on top, so that a triangle within the radius is met early.
                bool leftNearer = dl < dr;
                if (leftNearer ? dr < r2 : dl < r2) stack[top++] = leftNearer ? node.Right : node.Left;
                if (leftNearer ? dl < r2 : dr < r2) stack[top++] = leftNearer ? node.Left : node.Right;
            }
            return false;
        }

        /// <summary>As above, among triangles whose piece (<paramref name="trianglePiece"/>) is
        /// allowed (<paramref name="allowedPieces"/>; null allows every piece).</summary>
        public SurfacePoint Closest(Vec3 query, Vec3 normal, double maxDistance, int[] trianglePiece, bool[] allowedPieces)
        {
            var best = new SurfacePoint { Triangle = -1, Distance = maxDistance };
            if (_nodes.Length == 0) return best;
            var q = new Query(this, query, normal, trianglePiece, allowedPieces);
            double best2 = maxDistance * maxDistance;
            Search(0, in q, ref best, ref best2);
            return best;
        }

        /// <summary>One query's fixed part: the point, its normal filter and the pieces allowed.</summary>
        readonly struct Query
        {
            public readonly Vec3 Point, Normal, Unit;
            public readonly bool Filter, Cone;
            public readonly int[] TrianglePiece;
            public readonly bool[] AllowedPieces;
            public readonly double Roundoff2;

            public Query(TriangleTree tree, Vec3 point, Vec3 normal, int[] trianglePiece, bool[] allowedPieces)
            {
                Point = point;
                Normal = normal;
                Filter = normal.LengthSquared > 0;
                Unit = Filter ? normal.Normalized() : Vec3.Zero;
                // A normal too small or too large to normalise still filters triangles, but not nodes.
                Cone = Filter && Unit.LengthSquared > 0 && Unit.IsFinite;
                TrianglePiece = trianglePiece;
                AllowedPieces = allowedPieces;
                double roundoff = 64 * Epsilon * Math.Max(tree._extent, MaxAbs(point));
                Roundoff2 = roundoff * roundoff;
            }
        }

        /// <summary>The subtree of node <paramref name="start"/> searched for a triangle nearer than
        /// √<paramref name="best2"/>; <paramref name="best"/> and <paramref name="best2"/> are updated
        /// with each nearer one found.</summary>
        void Search(int start, in Query query, ref SurfacePoint best, ref double best2)
        {
            var p = query.Point;
            var normal = query.Normal;
            bool filter = query.Filter, cone = query.Cone;
            var unit = query.Unit;
            var allowedPieces = query.AllowedPieces;
            var trianglePiece = query.TrianglePiece;
            double roundoff2 = query.Roundoff2;
            // Depth-first with an explicit stack of (node, its box's squared distance): at most
            // one pending sibling per level, so depth + 1 places suffice.
            Span<int> stack = stackalloc int[_depth + 1];
            Span<double> stackDistance = stackalloc double[_depth + 1];
            int top = 0;
            double startDistance = BoxDistanceSquared(p, _nodes[start].Min, _nodes[start].Max);
            if (startDistance < best2 && !(cone && FacesAway(in _nodes[start], unit))) { stack[0] = start; stackDistance[0] = startDistance; top = 1; }
            var nodes = _nodes;
            while (top > 0)
            {
                top--;
                if (stackDistance[top] >= best2) continue;
                ref readonly Node node = ref nodes[stack[top]];
                if (node.Left < 0)
                {
                    for (int i = node.Start, end = node.Start + node.Count; i < end; i++)
                    {
                        if (filter && !(Vec3.Dot(_placeNormal[i], normal) > 0)) continue;
                        int t = _order[i];
                        if (allowedPieces != null && !allowedPieces[trianglePiece[t]]) continue;
                        // The triangle's plane is no farther than the triangle: where the plane is
                        // clearly farther than the best so far (PlaneSlack), so is the triangle.
                        var a = _corner[3 * i];
                        var e = p - a;
                        double h = Vec3.Dot(e, _placeNormal[i]);
                        if (h * h > best2 * (1 + 1e-6) + 2e6 * (e.LengthSquared * _planeSlack[i] + roundoff2)) continue;
                        var q = ClosestPointOnTriangle.Find(p, a, _corner[3 * i + 1], _corner[3 * i + 2], out double u, out double v, out double w);
                        double d2 = (q - p).LengthSquared;
                        if (d2 < best2)
                        {
                            best2 = d2;
                            best = new SurfacePoint { Triangle = t, Point = q, U = u, V = v, W = w, Distance = Math.Sqrt(d2) };
                        }
                    }
                    continue;
                }
                // Visit the nearer child first so the bound tightens early; a child no nearer
                // than the best so far is never pushed (the bound only shrinks).
                ref readonly Node l = ref nodes[node.Left];
                ref readonly Node r = ref nodes[node.Right];
                double dl = BoxDistanceSquared(p, l.Min, l.Max), dr = BoxDistanceSquared(p, r.Min, r.Max);
                int near = node.Left, far = node.Right;
                if (!(dl < dr)) { near = node.Right; far = node.Left; (dl, dr) = (dr, dl); }
                if (cone)
                {
                    // A child whose triangles all face away from the normal holds nothing to find.
                    if (FacesAway(in nodes[far], unit)) dr = double.PositiveInfinity;
                    if (FacesAway(in nodes[near], unit)) dl = double.PositiveInfinity;
                }
                if (dr < best2) { stack[top] = far; stackDistance[top] = dr; top++; }
                if (dl < best2) { stack[top] = near; stackDistance[top] = dl; top++; }
            }
        }

        /// <summary>The distance from <paramref name="query"/> to triangle <paramref name="triangle"/> (as
        /// <see cref="SurfacePoint.Triangle"/> numbers them) with its corners at <paramref name="positions"/>
        /// (null: the tree's), computed as a query computes it: at the tree's positions, a query's
        /// closest distance is at most this, which makes it a bound to start a query with.</summary>
        public double DistanceTo(int triangle, Vec3 query, Vec3[] positions = null)
        {
            var p = positions ?? _p;
            var q = ClosestPointOnTriangle.Find(query, p[_tri[3 * triangle]], p[_tri[3 * triangle + 1]], p[_tri[3 * triangle + 2]], out _, out _, out _);
            return Math.Sqrt((q - query).LengthSquared);
        }

        /// <summary>
        /// A bound to start a query with, from a triangle known to be near (its
        /// <see cref="DistanceTo"/> the query): just above that distance. The query then opens only
        /// boxes nearer than that and returns the same triangle and point as one started farther
        /// out, ties included: the nearest is no farther than that triangle, the order in which
        /// nodes are visited does not depend on the bound, and of triangles at exactly the same
        /// distance the first visited is kept either way.
        /// </summary>
        public static double BoundAbove(double distance) => Math.Max(distance * (1 + 1e-9), distance + 1e-100);

        const double Epsilon = 1.1102230246251565e-16; // 2^-53, a double's rounding

        static double MaxAbs(Vec3 p) => Math.Max(Math.Abs(p.X), Math.Max(Math.Abs(p.Y), Math.Abs(p.Z)));

        /// <summary>
        /// σ² for the plane test: the computed plane distance h = (q − a)·n̂ of a query q is within
        /// |q − a| σ of the true plane's, plus the rounding of positions (the query's roundoff),
        /// so the triangle lies at least |h| − |q − a| σ − roundoff away, and is skipped only when that
        /// is farther than the best so far (the test's squared form is looser by a factor
        /// (1 + 10⁻⁶) and 2·10⁶ on the slack: no square root per triangle). σ = 14 ε |u| |v| / |u × v|
        /// + 10 ε with u, v the edges from a (the cross product's rounding over its length: large
        /// for a sliver, whose computed normal may point almost anywhere), ∞ for a degenerate one.
        /// Why: most triangles a query tests lie beside it, not in front, and are ruled out by
        /// a dot product instead of a closest point (the landmarks' fits: a third fewer).
        /// </summary>
        static double PlaneSlack(Vec3 a, Vec3 b, Vec3 c)
        {
            var u = b - a;
            var v = c - a;
            double w = Vec3.Cross(u, v).Length;
            if (!(w > 0) || double.IsInfinity(w)) return double.PositiveInfinity;
            double sigma = 14 * Epsilon * u.Length * v.Length / w + 10 * Epsilon;
            return sigma * sigma;
        }

        static bool FacesAway(in Node node, Vec3 unitNormal) => Vec3.Dot(node.ConeAxis, unitNormal) < node.ConeLimit;

        static double BoxDistanceSquared(Vec3 p, Vec3 lo, Vec3 hi)
        {
            double dx = Math.Max(0, Math.Max(lo.X - p.X, p.X - hi.X));
            double dy = Math.Max(0, Math.Max(lo.Y - p.Y, p.Y - hi.Y));
            double dz = Math.Max(0, Math.Max(lo.Z - p.Z, p.Z - hi.Z));
            return dx * dx + dy * dy + dz * dz;
        }
    }
}
