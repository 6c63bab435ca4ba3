using System;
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
    public static class PassThrough
    {
        /// <summary>How many vertices of <paramref name="shape"/> pass through another piece's
        /// surface; <paramref name="piece"/>: each vertex's piece (−1: none).</summary>
        public static int Count(Vec3[] neutral, Vec3[] shape, int[] triangles, int[] piece, int pieceCount, double moveTolerance)
        {
            int m = triangles.Length / 3;
            var trianglePiece = new int[m];
            var use = new bool[m];
            for (int t = 0; t < m; t++)
            {
                trianglePiece[t] = piece[triangles[3 * t]];
                use[t] = trianglePiece[t] >= 0;
            }
            if (pieceCount < 2) return 0;
            TriangleTree before = null, after = null;
            var allowed = new bool[pieceCount][];
            int count = 0;
            for (int v = 0; v < neutral.Length; v++)
            {
                int p = piece[v];
                if (p < 0) continue;
                double moved = (shape[v] - neutral[v]).Length;
                if (!(moved > moveTolerance)) continue;
                before ??= new TriangleTree(neutral, triangles, use);
                after ??= new TriangleTree(shape, triangles, use);
                if (allowed[p] == null)
                {
                    allowed[p] = new bool[pieceCount];
                    for (int q = 0; q < pieceCount; q++) allowed[p][q] = q != p;
                }
                double radius = 2 * moved;
                var h0 = before.Closest(neutral[v], Vec3.Zero, radius, trianglePiece, allowed[p]);
                if (!h0.Found || !(Side(before, h0, neutral[v]) > 0)) continue;
                var h1 = after.Closest(shape[v], Vec3.Zero, radius, trianglePiece, allowed[p]);
                if (h1.Found && Side(after, h1, shape[v]) < 0) count++;
            }
            return count;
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
