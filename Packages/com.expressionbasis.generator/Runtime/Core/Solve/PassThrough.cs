using System;
using System.Collections.Generic;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Closure's rule "nothing passes through a surface it did not pass through in the template"
    /// (issue 8), found here and enforced by <see cref="PushOut"/> after the solve: the vertices of
    /// one piece that an expression takes from in front of another piece's surface to behind it
    /// (the lid through an eyeball pushed forward). A vertex counts when, in the neutral and in
    /// the expression, its closest point on the other pieces (within twice its displacement) lies
    /// clearly off the surface along the normal (|signed distance| ≥ half the distance, so not
    /// off an open surface's edge), in front in the neutral and behind in the expression.
    /// </summary>
    public sealed class PassThrough
    {
        readonly Vec3[] _neutral;
        readonly int[] _triangles, _piece;
        readonly int[][] _pieceTriangles; // each piece's triangles
        readonly PieceTrees _before;
        readonly Known[] _nearest; // per vertex, in the neutral: the closest point on another piece, and the radius it was searched in
        readonly EdgeLists _neighbours;

        /// <summary>One vertex's cached neutral search, replaced whole (a reference is read or
        /// written at once, so threads need no lock; two that search the same vertex at once
        /// both store a correct answer).</summary>
        sealed class Known
        {
            public double Radius;
            public SurfacePoint Hit;
            public TriangleTree Tree;
        }

        /// <summary><paramref name="piece"/>: each vertex's piece (−1: none).</summary>
        public PassThrough(Vec3[] neutral, int[] triangles, int[] piece, int pieceCount)
        {
            _neutral = neutral;
            _triangles = triangles;
            _piece = piece;
            int m = triangles.Length / 3;
            var count = new int[Math.Max(pieceCount, 0)];
            for (int t = 0; t < m; t++) if (piece[triangles[3 * t]] >= 0) count[piece[triangles[3 * t]]]++;
            _pieceTriangles = new int[count.Length][];
            for (int q = 0; q < count.Length; q++) _pieceTriangles[q] = new int[count[q]];
            Array.Clear(count, 0, count.Length);
            for (int t = 0; t < m; t++)
            {
                int q = piece[triangles[3 * t]];
                if (q >= 0) _pieceTriangles[q][count[q]++] = t;
            }
            if (pieceCount >= 2) _before = new PieceTrees(neutral, triangles, _pieceTriangles);
            _nearest = new Known[neutral.Length];
            _neighbours = new EdgeLists(neutral.Length, triangles);
        }

        // The searches below start from a bound (TriangleTree.BoundAbove): a query's radius is twice
        // or four times the vertex's motion, centimetres around a lip, and a search started there
        // tested about 90 triangles before it came near (the ICT job's check: 3.2 M triangle tests,
        // 1.6 M with the bounds; the check was a fifth of that job).

        /// <summary>The vertex's closest point on another piece in the neutral within
        /// <paramref name="radius"/>, searched once per vertex (with the largest radius asked so
        /// far) for all shapes.</summary>
        (SurfacePoint hit, TriangleTree tree) Nearest(int v, double radius)
        {
            var known = Volatile.Read(ref _nearest[v]);
            if (known == null || known.Radius < radius)
            {
                // A neighbour's closest point (on the same piece, so on another piece than v's too) bounds v's.
                double bound = double.PositiveInfinity;
                for (int k = _neighbours.Start[v]; k < _neighbours.Start[v + 1]; k++)
                {
                    var near = Volatile.Read(ref _nearest[_neighbours.Neighbour[k]]);
                    if (near != null && near.Hit.Found) bound = Math.Min(bound, TriangleTree.BoundAbove(near.Tree.DistanceTo(near.Hit.Triangle, _neutral[v])));
                }
                var (hit, tree) = _before.Closest(_neutral[v], 2 * radius, _piece[v], bound);
                known = new Known { Radius = 2 * radius, Hit = hit, Tree = tree };
                Volatile.Write(ref _nearest[v], known);
            }
            return known.Hit.Found && known.Hit.Distance < radius ? (known.Hit, known.Tree) : (new SurfacePoint { Triangle = -1 }, null);
        }

        /// <summary>The vertices of <paramref name="shape"/> that pass through another piece's
        /// surface (null when none can: fewer than two pieces, or nothing moves). Strict: clearly
        /// behind it, by 2% of the vertex's displacement; loose (to compare with): not clearly in
        /// front, so that round-off on a vertex that touches the surface is not a difference.
        /// <paramref name="only"/>: check these vertices only (null: all).</summary>
        public bool[] Flags(Vec3[] shape, double moveTolerance, bool strict, IReadOnlyList<int> only = null)
        {
            if (_before == null) return null;
            PieceTrees after = null;
            bool[] flags = null;
            Dictionary<int, (TriangleTree tree, int triangle)> hits = null; // this shape's closest points so far
            int count = only?.Count ?? _neutral.Length;
            for (int i = 0; i < count; i++)
            {
                int v = only != null ? only[i] : i;
                int p = _piece[v];
                if (p < 0) continue;
                double moved = (shape[v] - _neutral[v]).Length;
                if (!(moved > moveTolerance)) continue;
                double radius = 2 * moved;
                var (h0, t0) = Nearest(v, radius);
                if (!h0.Found || !(Side(t0, h0, _neutral[v]) > 0)) continue;
                after ??= new PieceTrees(_before, shape, Region(shape, moveTolerance, only));
                // The triangle nearest in the neutral, where the shape has moved it, and the
                // neighbours' nearest in the shape bound the search.
                hits ??= new Dictionary<int, (TriangleTree, int)>();
                double bound = TriangleTree.BoundAbove(t0.DistanceTo(h0.Triangle, shape[v], shape));
                for (int k = _neighbours.Start[v]; k < _neighbours.Start[v + 1]; k++)
                    if (hits.TryGetValue(_neighbours.Neighbour[k], out var near)) bound = Math.Min(bound, TriangleTree.BoundAbove(near.tree.DistanceTo(near.triangle, shape[v])));
                var (h1, t1) = after.Closest(shape[v], radius, p, bound);
                if (!h1.Found) continue;
                hits[v] = (t1, h1.Triangle);
                var d = shape[v] - h1.Point;
                double behind = -Vec3.Dot(d, t1.Normal(h1.Triangle)); // > 0 behind the surface
                bool through = strict ? behind > 0.02 * moved && behind >= 0.5 * d.Length : behind > -0.02 * moved;
                if (through) (flags ??= new bool[_neutral.Length])[v] = true;
            }
            after?.Release();
            return flags;
        }

        /// <summary>
        /// Moves each vertex of <paramref name="shape"/> that <paramref name="push"/> flags back in
        /// front of the other piece's surface it passed through: to its closest point there, plus
        /// 1% of the vertex's displacement along the surface normal (in front, and little enough
        /// that two lids meeting over the eyeball still meet). The lid slides over the eyeball
        /// instead of through it. <paramref name="meeting"/>: target vertex pairs that should meet
        /// (closure's contacts). Returns how many moved.
        /// </summary>
        public int PushOut(Vec3[] shape, bool[] push, IReadOnlyList<(int a, int b)> meeting = null)
        {
            if (_before == null || push == null) return 0;
            var pushed = new List<int>();
            for (int v = 0; v < push.Length; v++) if (push[v]) pushed.Add(v);
            var trees = new PieceTrees(_before, shape, Region(shape, 0, pushed));
            var moves = new Dictionary<int, Vec3>();
            Vec3? Out(Vec3 q, double moved, int piece)
            {
                var (hit, tree) = trees.Closest(q, 2 * moved, piece);
                return hit.Found ? hit.Point + 0.01 * moved * tree.Normal(hit.Triangle) : (Vec3?)null;
            }
            for (int v = 0; v < push.Length; v++)
            {
                if (!push[v]) continue;
                var to = Out(shape[v], (shape[v] - _neutral[v]).Length, _piece[v]);
                if (to != null) moves[v] = to.Value;
            }
            // Two vertices that closure made meet (the lids' margins) and that are both pushed
            // out go to one point, over their midpoint: pushed apart along two normals, the lids
            // would open again by the curvature of the eyeball.
            if (meeting != null)
                foreach (var (a, b) in meeting)
                {
                    if (a == b || !moves.ContainsKey(a) || !moves.ContainsKey(b) || _piece[a] != _piece[b]) continue;
                    double moved = 0.5 * ((shape[a] - _neutral[a]).Length + (shape[b] - _neutral[b]).Length);
                    var to = Out(0.5 * (shape[a] + shape[b]), moved, _piece[a]);
                    if (to != null) moves[a] = moves[b] = to.Value;
                }
            trees.Release();
            foreach (var kv in moves) shape[kv.Key] = kv.Value; // after every query: the trees read shape
            return moves.Count;
        }

        /// <summary>Where a shape's queries can reach: the box of the vertices it moves by more
        /// than <paramref name="moveTolerance"/> (of <paramref name="only"/>, or all), grown by twice
        /// the largest such motion (a query's radius). The per-shape trees need only what lies
        /// there: a blink's queries stay around the eyes.</summary>
        (Vec3 low, Vec3 high) Region(Vec3[] shape, double moveTolerance, IReadOnlyList<int> only)
        {
            var low = new Vec3(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity);
            var high = -low;
            double reach = 0;
            int count = only?.Count ?? _neutral.Length;
            for (int i = 0; i < count; i++)
            {
                int v = only != null ? only[i] : i;
                if (_piece[v] < 0) continue;
                double moved = (shape[v] - _neutral[v]).Length;
                if (!(moved > moveTolerance)) continue;
                low = Vec3.Min(low, shape[v]);
                high = Vec3.Max(high, shape[v]);
                reach = Math.Max(reach, moved);
            }
            var grow = new Vec3(2 * reach, 2 * reach, 2 * reach);
            return (low - grow, high + grow);
        }

        /// <summary>+1 in front of the surface at the hit        /// <summary>+1 in front of the surface at the hit, −1 behind, 0 where it is unclear.</summary>
        static int Side(TriangleTree tree, SurfacePoint hit, Vec3 q)
        {
            var d = q - hit.Point;
            double s = Vec3.Dot(d, tree.Normal(hit.Triangle));
            if (!(Math.Abs(s) >= 0.5 * d.Length) || d.Length == 0) return 0;
            return s > 0 ? 1 : -1;
        }
    }

    /// <summary>One closest-point tree per piece, built when first asked, with the pieces' boxes:
    /// "the nearest point on another piece" opens only the trees of pieces within reach, rather
    /// than one tree whose boxes are full of the query's own piece. A shape's trees are the
    /// neutral's refitted (<see cref="TriangleTree.Refit"/>): a pass over a piece's triangles
    /// instead of a build (the sorting of which cost most of closure's check on the ICT job).</summary>
    sealed class PieceTrees
    {
        readonly Vec3[] _p;
        readonly int[] _triangles;
        readonly int[][] _kept;     // per piece: its triangles
        readonly int[][] _vertices; // per piece: its triangles' vertices
        readonly Vec3[] _min, _max; // per piece: the box of those (NaN: none)
        readonly TriangleTree[] _trees;
        readonly PieceTrees _neutral; // for a shape's trees: the neutral's, refitted
        readonly (Vec3 low, Vec3 high) _region; // ... for queries there
        readonly double[] _moved;     // ... and each piece's largest move from the neutral
        Stack<TriangleTree>[] _spare; // the neutral's: refitted trees given back, per piece, to refit into again

        /// <param name="pieceTriangles">Each piece's triangles.</param>
        public PieceTrees(Vec3[] positions, int[] triangles, int[][] pieceTriangles)
        {
            _p = positions;
            _triangles = triangles;
            _kept = pieceTriangles;
            _vertices = VerticesOf(positions.Length, triangles, pieceTriangles);
            _trees = new TriangleTree[_kept.Length];
            (_min, _max, _) = Boxes(positions, _vertices, null);
        }

        /// <summary>The trees of <paramref name="neutral"/> at a shape's <paramref name="positions"/>,
        /// each refitted when first asked, for queries inside <paramref name="region"/>.</summary>
        public PieceTrees(PieceTrees neutral, Vec3[] positions, (Vec3 low, Vec3 high) region)
        {
            _p = positions;
            _triangles = neutral._triangles;
            _neutral = neutral;
            _kept = neutral._kept;
            _vertices = neutral._vertices;
            _region = region;
            _trees = new TriangleTree[_kept.Length];
            (_min, _max, _moved) = Boxes(positions, _vertices, neutral._p);
        }

        /// <summary>Gives this shape's refitted trees back to the neutral's, to be refitted into for
        /// another shape; none of them may be queried after this.</summary>
        public void Release()
        {
            if (_neutral == null) return;
            lock (_neutral._trees)
            {
                _neutral._spare ??= new Stack<TriangleTree>[_trees.Length];
                for (int q = 0; q < _trees.Length; q++)
                {
                    if (_trees[q] == null) continue;
                    (_neutral._spare[q] ??= new Stack<TriangleTree>()).Push(_trees[q]);
                    _trees[q] = null;
                }
            }
        }

        TriangleTree TakeSpare(int q)
        {
            lock (_trees) return _spare?[q] != null && _spare[q].Count > 0 ? _spare[q].Pop() : null;
        }

        /// <summary>Each piece's vertices (those of its triangles).</summary>
        static int[][] VerticesOf(int vertexCount, int[] triangles, int[][] pieceTriangles)
        {
            var seen = new int[vertexCount];
            var result = new int[pieceTriangles.Length][];
            var list = new List<int>();
            for (int q = 0; q < pieceTriangles.Length; q++)
            {
                list.Clear();
                foreach (int t in pieceTriangles[q])
                    for (int k = 0; k < 3; k++)
                    {
                        int v = triangles[3 * t + k];
                        if (seen[v] == q + 1) continue;
                        seen[v] = q + 1;
                        list.Add(v);
                    }
                result[q] = list.ToArray();
            }
            return result;
        }

        /// <summary>Each piece's box at <paramref name="positions"/> (NaN: no vertex) and, given the
        /// neutral, the largest distance a vertex of it moved from there.</summary>
        static (Vec3[] min, Vec3[] max, double[] moved) Boxes(Vec3[] positions, int[][] vertices, Vec3[] neutral)
        {
            int pieces = vertices.Length;
            var min = new Vec3[pieces];
            var max = new Vec3[pieces];
            var moved = neutral != null ? new double[pieces] : null;
            for (int q = 0; q < pieces; q++)
            {
                if (vertices[q].Length == 0) { min[q] = max[q] = new Vec3(double.NaN, double.NaN, double.NaN); continue; }
                var lo = new Vec3(double.MaxValue, double.MaxValue, double.MaxValue);
                var hi = -lo;
                double most = 0;
                foreach (int v in vertices[q])
                {
                    var x = positions[v];
                    lo = Vec3.Min(lo, x);
                    hi = Vec3.Max(hi, x);
                    if (neutral != null) most = Math.Max(most, (x - neutral[v]).Length);
                }
                min[q] = lo;
                max[q] = hi;
                if (moved != null) moved[q] = most;
            }
            return (min, max, moved);
        }

        TriangleTree Tree(int q)
        {
            var made = Volatile.Read(ref _trees[q]); // built once, then read by every thread without the lock
            if (made != null) return made;
            if (_neutral != null)
            {
                var refitted = _neutral.Tree(q).Refit(_p, _region.low, _region.high, _moved[q], _neutral.TakeSpare(q)); // the neutral's lock, not this one's, while it builds
                lock (_trees) return _trees[q] ??= refitted;
            }
            lock (_trees)
            {
                if (_trees[q] != null) return _trees[q];
                // The piece's own triangles only (hits are indices into this list; only their
                // normals are used, from the same tree).
                var own = new int[3 * _kept[q].Length];
                for (int i = 0; i < _kept[q].Length; i++)
                {
                    int t = _kept[q][i];
                    own[3 * i] = _triangles[3 * t];
                    own[3 * i + 1] = _triangles[3 * t + 1];
                    own[3 * i + 2] = _triangles[3 * t + 2];
                }
                var tree = new TriangleTree(_p, own);
                Volatile.Write(ref _trees[q], tree);
                return tree;
            }
        }

        /// <summary>The closest point within <paramref name="radius"/> on a piece other than
        /// <paramref name="exclude"/>, and the tree it is on (for its normal); <paramref name="bound"/>:
        /// a distance the closest point is known to lie within (<see cref="TriangleTree.BoundAbove"/>), to start from.</summary>
        public (SurfacePoint hit, TriangleTree tree) Closest(Vec3 query, double radius, int exclude, double bound = double.PositiveInfinity)
        {
            var best = new SurfacePoint { Triangle = -1, Distance = Math.Min(radius, bound) };
            TriangleTree bestTree = null;
            for (int q = 0; q < _trees.Length; q++)
            {
                if (q == exclude || double.IsNaN(_min[q].X)) continue;
                double dx = Math.Max(0, Math.Max(_min[q].X - query.X, query.X - _max[q].X));
                double dy = Math.Max(0, Math.Max(_min[q].Y - query.Y, query.Y - _max[q].Y));
                double dz = Math.Max(0, Math.Max(_min[q].Z - query.Z, query.Z - _max[q].Z));
                if (dx * dx + dy * dy + dz * dz >= best.Distance * best.Distance) continue;
                var tree = Tree(q);
                var hit = tree.Closest(query, Vec3.Zero, best.Distance);
                if (hit.Found && hit.Distance < best.Distance) { best = hit; bestTree = tree; }
            }
            return (best, bestTree);
        }
    }
}
