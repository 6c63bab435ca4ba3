using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using MathNet.Numerics.LinearAlgebra;

namespace ExpressionBasis.Solve
{
    /// <summary>What the target's pieces without a counterpart do (<c>--unmatched-pieces</c>).</summary>
    public enum UnmatchedPieceMotion
    {
        /// <summary>Stay at the neutral in every expression.</summary>
        Stay = 0,
        /// <summary>Move rigidly with the transferred surface nearest to them (lower teeth follow
        /// the chin in jawOpen).</summary>
        Follow,
    }

    /// <summary>
    /// Moves each target piece without a counterpart rigidly: the best-fit rotation and
    /// translation (weighted Kabsch) of the transferred surface nearest to it, from the neutral to
    /// each expression. The surface nearest to the piece is, for each of its vertices, the nearest
    /// fully covered target triangle (cover 1, <see cref="TargetCoverage"/>); the corners of those
    /// triangles, each counted once for every piece vertex it is nearest to, are the points the
    /// fit follows (whole triangles, so that the points never lie on one line and the rotation is
    /// always determined). Their positions after the solve drive the piece, so the piece takes no
    /// part in the solve and the matrix is unchanged.
    /// </summary>
    public sealed class RigidFollow
    {
        readonly List<(int[] vertices, int[] anchors, double[] weights)> _pieces = new List<(int[], int[], double[])>();

        public int PieceCount => _pieces.Count;

        public RigidFollow(Vec3[] target, int[] triangles, bool[] valid, TargetCoverage coverage)
        {
            if (coverage.UnmatchedPieces.Count == 0) return;
            int m = triangles.Length / 3;
            var surface = new bool[m];
            bool any = false;
            for (int t = 0; t < m; t++) any |= surface[t] = valid[t] && coverage.Cover[t] >= 1;
            if (!any) for (int t = 0; t < m; t++) any |= surface[t] = valid[t] && coverage.Cover[t] > 0;
            if (!any) return; // nothing is transferred: the pieces stay
            var tree = new TriangleTree(target, triangles, surface);
            foreach (var piece in coverage.UnmatchedPieces)
            {
                var weight = new Dictionary<int, double>();
                foreach (int v in piece)
                {
                    var hit = tree.Closest(target[v], Vec3.Zero);
                    if (!hit.Found) continue;
                    for (int k = 0; k < 3; k++)
                    {
                        int a = triangles[3 * hit.Triangle + k];
                        weight.TryGetValue(a, out double sum);
                        weight[a] = sum + 1;
                    }
                }
                var anchors = new int[weight.Count];
                var weights = new double[weight.Count];
                int i = 0;
                foreach (var kv in weight) { anchors[i] = kv.Key; weights[i] = kv.Value; i++; }
                Array.Sort(anchors, weights);
                _pieces.Add((piece, anchors, weights));
            }
        }

        /// <summary>Sets the pieces' vertices of <paramref name="x"/> (one expression, solved) to
        /// the neutral moved by the fit of their anchors from <paramref name="neutral"/> to x.</summary>
        public void Apply(Vec3[] neutral, Vec3[] x)
        {
            foreach (var (vertices, anchors, weights) in _pieces)
            {
                var (rotation, translation) = Fit(anchors, weights, neutral, x);
                foreach (int v in vertices) x[v] = rotation * neutral[v] + translation;
            }
        }

        /// <summary>The rotation R and translation t minimising Σ wᵢ ‖R aᵢ + t − bᵢ‖² (Kabsch, with
        /// the sign fix that rules out a reflection).</summary>
        public static (Mat3 rotation, Vec3 translation) Fit(IReadOnlyList<int> index, IReadOnlyList<double> weight, Vec3[] from, Vec3[] to)
        {
            double total = 0;
            Vec3 ca = Vec3.Zero, cb = Vec3.Zero;
            for (int i = 0; i < index.Count; i++)
            {
                total += weight[i];
                ca += weight[i] * from[index[i]];
                cb += weight[i] * to[index[i]];
            }
            if (!(total > 0)) return (Mat3.Identity, Vec3.Zero);
            ca /= total;
            cb /= total;
            var h = Matrix<double>.Build.Dense(3, 3);
            for (int i = 0; i < index.Count; i++)
            {
                var a = from[index[i]] - ca;
                var b = to[index[i]] - cb;
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++)
                        h[r, c] += weight[i] * b[r] * a[c];
            }
            var svd = h.Svd(true);
            if (!(svd.S[1] > 1e-12 * svd.S[0])) return (Mat3.Identity, cb - ca); // no plane to turn: translate
            var sign = Matrix<double>.Build.DenseIdentity(3);
            if ((svd.U * svd.VT).Determinant() < 0) sign[2, 2] = -1;
            var rm = svd.U * sign * svd.VT;
            var rotation = new Mat3(rm[0, 0], rm[0, 1], rm[0, 2], rm[1, 0], rm[1, 1], rm[1, 2], rm[2, 0], rm[2, 1], rm[2, 2]);
            return (rotation, cb - rotation * ca);
        }
    }
}
