using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Closure's check of "nothing passes through a surface it did not pass through in the
    /// template" (issue 8) — a check that warns, not a constraint that enforces: the vertices of
    /// one piece that an expression takes from in front of another piece's surface to behind it
    /// (the lid through an eyeball pushed forward). A vertex counts when, in the neutral and in
    /// the expression, its closest point on the other pieces (within twice its displacement) lies
    /// clearly off the surface along the normal (|signed distance| ≥ half the distance, so not
    /// off an open surface's edge), in front in the neutral and behind in the expression.
    /// </summary>
    public sealed class PassThrough
    {
        readonly Vec3[] _neutral;
        readonly int[] _triangles, _piece, _trianglePiece;
        readonly bool[] _use;
        readonly int _pieceCount;
        readonly bool[][] _allowed;
        readonly TriangleTree _before;
        readonly object _lock = new object();
        readonly Dictionary<int, SurfacePoint> _nearest = new Dictionary<int, SurfacePoint>(); // per vertex, in the neutral
        readonly double[] _radius; // the radius each _nearest entry was searched with

        /// <summary><paramref name="piece"/>: each vertex's piece (−1: none).</summary>
        public PassThrough(Vec3[] neutral, int[] triangles, int[] piece, int pieceCount)
        {
            _neutral = neutral;
            _triangles = triangles;
            _piece = piece;
            _pieceCount = pieceCount;
            int m = triangles.Length / 3;
            _trianglePiece = new int[m];
            _use = new bool[m];
            for (int t = 0; t < m; t++)
            {
                _trianglePiece[t] = piece[triangles[3 * t]];
                _use[t] = _trianglePiece[t] >= 0;
            }
            _allowed = new bool[pieceCount][];
            for (int p = 0; p < pieceCount; p++)
            {
                _allowed[p] = new bool[pieceCount];
                for (int q = 0; q < pieceCount; q++) _allowed[p][q] = q != p;
            }
            if (pieceCount >= 2) _before = new TriangleTree(neutral, triangles, _use);
            _radius = new double[neutral.Length];
        }

        /// <summary>The vertex's closest point on another piece in the neutral within
        /// <paramref name="radius"/>, searched once per vertex (with the largest radius asked so
        /// far) for all shapes.</summary>
        SurfacePoint Nearest(int v, double radius)
        {
            lock (_lock)
                if (_radius[v] >= radius && _nearest.TryGetValue(v, out var known))
                    return known.Found && known.Distance < radius ? known : new SurfacePoint { Triangle = -1 };
            var hit = _before.Closest(_neutral[v], Vec3.Zero, 2 * radius, _trianglePiece, _allowed[_piece[v]]);
            lock (_lock)
            {
                if (2 * radius > _radius[v]) { _radius[v] = 2 * radius; _nearest[v] = hit; }
            }
            return hit.Found && hit.Distance < radius ? hit : new SurfacePoint { Triangle = -1 };
        }

        /// <summary>The vertices of <paramref name="shape"/> that pass through another piece's
        /// surface (null when none can: fewer than two pieces, or nothing moves). Strict: clearly
        /// behind it, by 2% of the vertex's displacement; loose (to compare with): not clearly in
        /// front, so that round-off on a vertex that touches the surface is not a difference.</summary>
        public bool[] Flags(Vec3[] shape, double moveTolerance, bool strict)
        {
            if (_before == null) return null;
            TriangleTree after = null;
            bool[] flags = null;
            for (int v = 0; v < _neutral.Length; v++)
            {
                int p = _piece[v];
                if (p < 0) continue;
                double moved = (shape[v] - _neutral[v]).Length;
                if (!(moved > moveTolerance)) continue;
                double radius = 2 * moved;
                var h0 = Nearest(v, radius);
                if (!h0.Found || !(Side(_before, h0, _neutral[v]) > 0)) continue;
                after ??= new TriangleTree(shape, _triangles, _use);
                var h1 = after.Closest(shape[v], Vec3.Zero, radius, _trianglePiece, _allowed[p]);
                if (!h1.Found) continue;
                var d = shape[v] - h1.Point;
                double behind = -Vec3.Dot(d, after.Normal(h1.Triangle)); // > 0 behind the surface
                bool through = strict ? behind > 0.02 * moved && behind >= 0.5 * d.Length : behind > -0.02 * moved;
                if (through) (flags ??= new bool[_neutral.Length])[v] = true;
            }
            return flags;
        }

        /// <summary>+1 in front of the surface at the hit, −1 behind, 0 where it is unclear.</summary>
        static int Side(TriangleTree tree, SurfacePoint hit, Vec3 q)
        {
            var d = q - hit.Point;
            double s = Vec3.Dot(d, tree.Normal(hit.Triangle));
            if (!(Math.Abs(s) >= 0.5 * d.Length) || d.Length == 0) return 0;
            return s > 0 ? 1 : -1;
        }
    }
}
