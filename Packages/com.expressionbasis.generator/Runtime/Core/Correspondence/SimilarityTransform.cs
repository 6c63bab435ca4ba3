using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;
using MathNet.Numerics.LinearAlgebra;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// p ↦ s R p + t: the similarity that best aligns the source neutral to the target neutral
    /// over corresponding points (Umeyama's closed-form Procrustes: SVD of the cross-covariance,
    /// with the sign fix that rules out a reflection). It lets a Y-up centimetre template drive a
    /// Z-up metre character: source gradients are then expressed in the target's frame as R S Rᵀ.
    /// </summary>
    public sealed class SimilarityTransform
    {
        public double Scale { get; }
        public Mat3 Rotation { get; }
        public Vec3 Translation { get; }
        /// <summary>Root-mean-square distance between aligned source points and target points.</summary>
        public double RmsError { get; private set; }

        public SimilarityTransform(double scale, Mat3 rotation, Vec3 translation)
        {
            Scale = scale;
            Rotation = rotation;
            Translation = translation;
        }

        public static SimilarityTransform Identity => new SimilarityTransform(1, Mat3.Identity, Vec3.Zero);

        public Vec3 Apply(Vec3 p) => Scale * (Rotation * p) + Translation;

        /// <summary>A displacement (difference of points) maps by s R only.</summary>
        public Vec3 ApplyToVector(Vec3 d) => Scale * (Rotation * d);

        /// <summary>A deformation gradient in the source frame, expressed in the target frame: R S Rᵀ
        /// (the scale cancels: a gradient is a ratio of edges).</summary>
        public Mat3 ApplyToGradient(Mat3 s) => Rotation * s * Rotation.Transpose();

        public Vec3[] Apply(IReadOnlyList<Vec3> points)
        {
            var r = new Vec3[points.Count];
            for (int i = 0; i < r.Length; i++) r[i] = Apply(points[i]);
            return r;
        }

        /// <summary>Least-squares similarity mapping <paramref name="source"/>[i] onto
        /// <paramref name="target"/>[i]. With <paramref name="allowReflection"/> the sign fix is
        /// left out: the best fit over rotations and reflections (its <see cref="Rotation"/> may
        /// then have determinant −1), which the marker check uses to recognise markers swapped
        /// left/right; never for the transfer itself.</summary>
        public static SimilarityTransform Fit(IReadOnlyList<Vec3> source, IReadOnlyList<Vec3> target, bool allowReflection = false)
        {
            int n = source.Count;
            if (n != target.Count) throw new ArgumentException("point counts differ");
            if (n == 0) return Identity;
            Vec3 ms = Vec3.Zero, mt = Vec3.Zero;
            for (int i = 0; i < n; i++) { ms += source[i]; mt += target[i]; }
            ms /= n;
            mt /= n;
            var cov = Matrix<double>.Build.Dense(3, 3);
            double varS = 0;
            for (int i = 0; i < n; i++)
            {
                var a = source[i] - ms;
                var b = target[i] - mt;
                varS += a.LengthSquared;
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++)
                        cov[r, c] += b[r] * a[c];
            }
            if (!(varS > 0))
                return new SimilarityTransform(1, Mat3.Identity, mt - ms);
            cov /= n;
            varS /= n;
            var svd = cov.Svd(true);
            var u = svd.U;
            var vt = svd.VT;
            var sign = Matrix<double>.Build.DenseIdentity(3);
            if (!allowReflection && (u * vt).Determinant() < 0) sign[2, 2] = -1;
            var rm = u * sign * vt;
            double traceDS = 0;
            for (int i = 0; i < 3; i++) traceDS += svd.S[i] * sign[i, i];
            double scale = traceDS / varS;
            var rot = new Mat3(rm[0, 0], rm[0, 1], rm[0, 2], rm[1, 0], rm[1, 1], rm[1, 2], rm[2, 0], rm[2, 1], rm[2, 2]);
            var t = mt - scale * (rot * ms);
            var result = new SimilarityTransform(scale, rot, t);
            double err = 0;
            for (int i = 0; i < n; i++) err += (result.Apply(source[i]) - target[i]).LengthSquared;
            result.RmsError = Math.Sqrt(err / n);
            return result;
        }

        /// <summary>Rotation angle in degrees and its axis, for reports.</summary>
        public (double degrees, Vec3 axis) AxisAngle()
        {
            var r = Rotation;
            double cos = Math.Max(-1, Math.Min(1, (r.M00 + r.M11 + r.M22 - 1) / 2));
            var axis = new Vec3(r.M21 - r.M12, r.M02 - r.M20, r.M10 - r.M01);
            if (axis.LengthSquared < 1e-20 && cos < 0)
            {
                // 180°: the axis is the column of R + I with the largest norm.
                var p = r + Mat3.Identity;
                axis = p.Column(0);
                if (p.Column(1).LengthSquared > axis.LengthSquared) axis = p.Column(1);
                if (p.Column(2).LengthSquared > axis.LengthSquared) axis = p.Column(2);
            }
            return (Math.Acos(cos) * 180 / Math.PI, axis.Normalized());
        }
    }
}
