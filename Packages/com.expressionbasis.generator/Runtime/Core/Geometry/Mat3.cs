using System;

namespace ExpressionBasis.Geometry
{
    /// <summary>A 3×3 matrix, row-major (M[r, c]). Written by hand rather than with Math.NET's
    /// dense matrices because the transfer builds and multiplies one per triangle per expression
    /// (about three million on a real head): a heap-allocated matrix per triangle would cost more
    /// than the whole sparse solve. Math.NET is used where a real decomposition is needed (the SVD
    /// of the Procrustes alignment).</summary>
    public readonly struct Mat3
    {
        public readonly double M00, M01, M02, M10, M11, M12, M20, M21, M22;

        public Mat3(double m00, double m01, double m02, double m10, double m11, double m12,
                    double m20, double m21, double m22)
        {
            M00 = m00; M01 = m01; M02 = m02; M10 = m10; M11 = m11; M12 = m12; M20 = m20; M21 = m21; M22 = m22;
        }

        public static readonly Mat3 Identity = new Mat3(1, 0, 0, 0, 1, 0, 0, 0, 1);
        public static readonly Mat3 Zero = new Mat3(0, 0, 0, 0, 0, 0, 0, 0, 0);

        /// <summary>The matrix whose columns are a, b, c.</summary>
        public static Mat3 FromColumns(Vec3 a, Vec3 b, Vec3 c) =>
            new Mat3(a.X, b.X, c.X, a.Y, b.Y, c.Y, a.Z, b.Z, c.Z);

        public static Mat3 FromRows(Vec3 a, Vec3 b, Vec3 c) =>
            new Mat3(a.X, a.Y, a.Z, b.X, b.Y, b.Z, c.X, c.Y, c.Z);

        /// <summary>The outer product a bᵀ.</summary>
        public static Mat3 Outer(Vec3 a, Vec3 b) =>
            new Mat3(a.X * b.X, a.X * b.Y, a.X * b.Z, a.Y * b.X, a.Y * b.Y, a.Y * b.Z, a.Z * b.X, a.Z * b.Y, a.Z * b.Z);

        public double this[int r, int c] => r switch
        {
            0 => c == 0 ? M00 : c == 1 ? M01 : M02,
            1 => c == 0 ? M10 : c == 1 ? M11 : M12,
            _ => c == 0 ? M20 : c == 1 ? M21 : M22,
        };

        public Vec3 Row(int r) => r == 0 ? new Vec3(M00, M01, M02) : r == 1 ? new Vec3(M10, M11, M12) : new Vec3(M20, M21, M22);
        public Vec3 Column(int c) => c == 0 ? new Vec3(M00, M10, M20) : c == 1 ? new Vec3(M01, M11, M21) : new Vec3(M02, M12, M22);

        public double Determinant =>
            M00 * (M11 * M22 - M12 * M21) - M01 * (M10 * M22 - M12 * M20) + M02 * (M10 * M21 - M11 * M20);

        public Mat3 Transpose() => new Mat3(M00, M10, M20, M01, M11, M21, M02, M12, M22);

        /// <summary>Inverse by the adjugate; false when the matrix is singular (|det| not above
        /// <paramref name="minAbsDeterminant"/>).</summary>
        public bool TryInvert(out Mat3 inverse, double minAbsDeterminant = 0)
        {
            double c00 = M11 * M22 - M12 * M21, c01 = M12 * M20 - M10 * M22, c02 = M10 * M21 - M11 * M20;
            double det = M00 * c00 + M01 * c01 + M02 * c02;
            if (!(Math.Abs(det) > minAbsDeterminant) || double.IsInfinity(det))
            {
                inverse = Zero;
                return false;
            }
            double s = 1.0 / det;
            inverse = new Mat3(
                c00 * s, (M02 * M21 - M01 * M22) * s, (M01 * M12 - M02 * M11) * s,
                c01 * s, (M00 * M22 - M02 * M20) * s, (M02 * M10 - M00 * M12) * s,
                c02 * s, (M01 * M20 - M00 * M21) * s, (M00 * M11 - M01 * M10) * s);
            return true;
        }

        public static Mat3 operator *(Mat3 a, Mat3 b) => new Mat3(
            a.M00 * b.M00 + a.M01 * b.M10 + a.M02 * b.M20, a.M00 * b.M01 + a.M01 * b.M11 + a.M02 * b.M21, a.M00 * b.M02 + a.M01 * b.M12 + a.M02 * b.M22,
            a.M10 * b.M00 + a.M11 * b.M10 + a.M12 * b.M20, a.M10 * b.M01 + a.M11 * b.M11 + a.M12 * b.M21, a.M10 * b.M02 + a.M11 * b.M12 + a.M12 * b.M22,
            a.M20 * b.M00 + a.M21 * b.M10 + a.M22 * b.M20, a.M20 * b.M01 + a.M21 * b.M11 + a.M22 * b.M21, a.M20 * b.M02 + a.M21 * b.M12 + a.M22 * b.M22);

        public static Vec3 operator *(Mat3 a, Vec3 v) => new Vec3(
            a.M00 * v.X + a.M01 * v.Y + a.M02 * v.Z,
            a.M10 * v.X + a.M11 * v.Y + a.M12 * v.Z,
            a.M20 * v.X + a.M21 * v.Y + a.M22 * v.Z);

        public static Mat3 operator *(double s, Mat3 a) => new Mat3(
            s * a.M00, s * a.M01, s * a.M02, s * a.M10, s * a.M11, s * a.M12, s * a.M20, s * a.M21, s * a.M22);

        public static Mat3 operator +(Mat3 a, Mat3 b) => new Mat3(
            a.M00 + b.M00, a.M01 + b.M01, a.M02 + b.M02, a.M10 + b.M10, a.M11 + b.M11, a.M12 + b.M12,
            a.M20 + b.M20, a.M21 + b.M21, a.M22 + b.M22);

        public static Mat3 operator -(Mat3 a, Mat3 b) => a + (-1.0 * b);

        /// <summary>Squared Frobenius norm.</summary>
        public double FrobeniusSquared =>
            M00 * M00 + M01 * M01 + M02 * M02 + M10 * M10 + M11 * M11 + M12 * M12 + M20 * M20 + M21 * M21 + M22 * M22;
    }
}
