using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;
using MathNet.Numerics.LinearAlgebra;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// Starting rotations for the pose search: the 24 axis-aligned ones (a Y-up or Z-up target
    /// facing any axis) and the 4 proper ones that carry the template's principal axes onto the
    /// target's (a target turned by an arbitrary angle).
    /// </summary>
    public static class PoseCandidates
    {
        /// <summary>The 24 rotations that permute the axes with signs (determinant +1).</summary>
        public static List<Mat3> AxisAligned()
        {
            var result = new List<Mat3>();
            var perms = new[] { new[] { 0, 1, 2 }, new[] { 0, 2, 1 }, new[] { 1, 0, 2 }, new[] { 1, 2, 0 }, new[] { 2, 0, 1 }, new[] { 2, 1, 0 } };
            foreach (var p in perms)
                for (int signs = 0; signs < 8; signs++)
                {
                    var m = new double[3, 3];
                    for (int r = 0; r < 3; r++) m[r, p[r]] = (signs >> r & 1) == 0 ? 1 : -1;
                    var rot = new Mat3(m[0, 0], m[0, 1], m[0, 2], m[1, 0], m[1, 1], m[1, 2], m[2, 0], m[2, 1], m[2, 2]);
                    if (rot.Determinant > 0) result.Add(rot);
                }
            return result;
        }

        /// <summary>R = E_T D E_Sᵀ for the four sign choices D with det R = +1 (E: principal axes as columns).</summary>
        public static List<Mat3> PrincipalAxes(IReadOnlyList<Vec3> source, IReadOnlyList<Vec3> target)
        {
            var es = Axes(source);
            var et = Axes(target);
            var result = new List<Mat3>();
            if (es == null || et == null) return result;
            for (int signs = 0; signs < 8; signs++)
            {
                var d = Matrix<double>.Build.DenseDiagonal(3, 3, i => (signs >> i & 1) == 0 ? 1.0 : -1.0);
                var r = et * d * es.Transpose();
                if (r.Determinant() < 0) continue;
                result.Add(new Mat3(r[0, 0], r[0, 1], r[0, 2], r[1, 0], r[1, 1], r[1, 2], r[2, 0], r[2, 1], r[2, 2]));
            }
            return result;
        }

        /// <summary>Eigenvectors of the covariance, largest first, as columns (null for a degenerate cloud).</summary>
        static Matrix<double> Axes(IReadOnlyList<Vec3> p)
        {
            if (p.Count < 3) return null;
            var mean = Vec3.Zero;
            foreach (var v in p) mean += v;
            mean /= p.Count;
            var cov = Matrix<double>.Build.Dense(3, 3);
            foreach (var v in p)
            {
                var d = v - mean;
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++) cov[r, c] += d[r] * d[c];
            }
            var evd = cov.Evd(Symmetricity.Symmetric);
            var values = evd.EigenValues;
            var order = new[] { 0, 1, 2 };
            Array.Sort(order, (a, b) => values[b].Real.CompareTo(values[a].Real));
            if (!(values[order[0]].Real > 0)) return null;
            var e = Matrix<double>.Build.Dense(3, 3);
            for (int k = 0; k < 3; k++) e.SetColumn(k, evd.EigenVectors.Column(order[k]));
            return e;
        }
    }
}
