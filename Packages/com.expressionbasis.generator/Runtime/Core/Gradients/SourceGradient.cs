using ExpressionBasis.Geometry;

namespace ExpressionBasis.Gradients
{
    /// <summary>
    /// Equation (1): the source deformation gradient S_j = Ṽ V⁻¹ of triangle j, where
    /// V = [v2 − v1, v3 − v1, v4 − v1] and v4 = v1 + (v2 − v1) × (v3 − v1) / sqrt(|(v2 − v1) × (v3 − v1)|)
    /// lifts the triangle off its plane so the frame rotates and scales with it.
    /// </summary>
    public static class SourceGradient
    {
        /// <summary>The frame V of equation (1). A zero-area triangle gets a zero third column
        /// rather than 0/0, so an expression that collapses a triangle gives a finite gradient.</summary>
        public static Mat3 Frame(Vec3 v1, Vec3 v2, Vec3 v3)
        {
            var e1 = v2 - v1;
            var e2 = v3 - v1;
            var n = Vec3.Cross(e1, e2);
            double len = n.Length;
            var e3 = len > 0 ? n / System.Math.Sqrt(len) : Vec3.Zero;
            return Mat3.FromColumns(e1, e2, e3);
        }

        public static Mat3 Frame(Vec3[] p, int[] triangles, int j) =>
            Frame(p[triangles[3 * j]], p[triangles[3 * j + 1]], p[triangles[3 * j + 2]]);
    }

    /// <summary>The inverse neutral frames V⁻¹ of every source triangle, computed once; then
    /// S_j = Ṽ_j V_j⁻¹ for any expression costs one 3×3 product.</summary>
    public sealed class SourceFrames
    {
        public int[] Triangles { get; }
        public Mat3[] InverseNeutralFrame { get; }
        /// <summary>False for triangles degenerate in the source neutral (zero area, or too thin:
        /// <see cref="Degeneracy"/>): they have no gradient.</summary>
        public bool[] Valid { get; }
        public int DegenerateCount { get; }

        public SourceFrames(Vec3[] neutral, int[] triangles, double lengthScale)
        {
            Triangles = triangles;
            int m = triangles.Length / 3;
            InverseNeutralFrame = new Mat3[m];
            Valid = new bool[m];
            int degenerate = 0;
            for (int j = 0; j < m; j++)
            {
                var a = neutral[triangles[3 * j]];
                var b = neutral[triangles[3 * j + 1]];
                var c = neutral[triangles[3 * j + 2]];
                if (!Degeneracy.IsDegenerate(a, b, c, lengthScale) &&
                    SourceGradient.Frame(a, b, c).TryInvert(out var inv))
                {
                    InverseNeutralFrame[j] = inv;
                    Valid[j] = true;
                }
                else degenerate++;
            }
            DegenerateCount = degenerate;
        }

        /// <summary>S_j for the expression with vertex positions <paramref name="shape"/>.</summary>
        public Mat3 Gradient(int j, Vec3[] shape) => SourceGradient.Frame(shape, Triangles, j) * InverseNeutralFrame[j];

        /// <summary>
        /// R S_j Rᵀ for every source triangle j of <paramref name="shape"/> into <paramref name="into"/>
        /// (one per triangle, reused across shapes): the source gradients turned into the target's
        /// frame by the alignment's rotation R, as SimilarityTransform.ApplyToGradient(Gradient(j,
        /// shape)) gives them, operation for operation (so the same bits), in one loop with no
        /// delegate or interface call per triangle. Triangles degenerate in the neutral get R 0 Rᵀ.
        /// </summary>
        /// <param name="needed">Only these source triangles (null: all); the others' entries of
        /// <paramref name="into"/> are left as they were. A whole-head template onto a face needs
        /// the face's third of its triangles only.</param>
        public void AlignedGradients(Vec3[] shape, Mat3 rotation, Mat3[] into, bool[] needed = null)
        {
            int m = InverseNeutralFrame.Length;
            if (into.Length < m) throw new System.ArgumentException($"room for {into.Length} gradients, {m} needed", nameof(into));
            for (int j = 0; j < m; j++)
            {
                if (needed != null && !needed[j]) continue;
                into[j] = AlignedGradient(j, shape, in rotation);
            }
        }

        /// <summary>
        /// One triangle's R S_j Rᵀ, as <see cref="AlignedGradients"/> gives it (that loop calls this):
        /// for a caller that uses each gradient once, right away (the right-hand sides of a transfer
        /// onto the same topology), so that no array of them passes through memory.
        /// </summary>
        [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
        public Mat3 AlignedGradient(int j, Vec3[] shape, in Mat3 rotation)
        {
            var triangles = Triangles;
            // Frame(v1, v2, v3) * V⁻¹, then R (…) and (…) Rᵀ, written out on locals in Mat3's and
            // Vec3's own order of operations (each sum left to right), so the same bits as the
            // operators give, without 72-byte matrices passing through memory three times a
            // triangle (about a sixth faster on .NET; more on a weaker JIT such as Mono's).
            double r00 = rotation.M00, r01 = rotation.M01, r02 = rotation.M02;
            double r10 = rotation.M10, r11 = rotation.M11, r12 = rotation.M12;
            double r20 = rotation.M20, r21 = rotation.M21, r22 = rotation.M22;
            int t = 3 * j;
            Vec3 v1 = shape[triangles[t]], v2 = shape[triangles[t + 1]], v3 = shape[triangles[t + 2]];
            // SourceGradient.Frame: columns a = v2 − v1, b = v3 − v1, c = (a × b) / sqrt|a × b|.
            double ax = v2.X - v1.X, ay = v2.Y - v1.Y, az = v2.Z - v1.Z;
            double bx = v3.X - v1.X, by = v3.Y - v1.Y, bz = v3.Z - v1.Z;
            double nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
            double length = System.Math.Sqrt(nx * nx + ny * ny + nz * nz);
            double cx = 0, cy = 0, cz = 0;
            if (length > 0)
            {
                double root = System.Math.Sqrt(length);
                cx = nx / root; cy = ny / root; cz = nz / root;
            }
            ref readonly var v = ref InverseNeutralFrame[j];
            // S = Frame V⁻¹
            double s00 = ax * v.M00 + bx * v.M10 + cx * v.M20, s01 = ax * v.M01 + bx * v.M11 + cx * v.M21, s02 = ax * v.M02 + bx * v.M12 + cx * v.M22;
            double s10 = ay * v.M00 + by * v.M10 + cy * v.M20, s11 = ay * v.M01 + by * v.M11 + cy * v.M21, s12 = ay * v.M02 + by * v.M12 + cy * v.M22;
            double s20 = az * v.M00 + bz * v.M10 + cz * v.M20, s21 = az * v.M01 + bz * v.M11 + cz * v.M21, s22 = az * v.M02 + bz * v.M12 + cz * v.M22;
            // Q = R S
            double q00 = r00 * s00 + r01 * s10 + r02 * s20, q01 = r00 * s01 + r01 * s11 + r02 * s21, q02 = r00 * s02 + r01 * s12 + r02 * s22;
            double q10 = r10 * s00 + r11 * s10 + r12 * s20, q11 = r10 * s01 + r11 * s11 + r12 * s21, q12 = r10 * s02 + r11 * s12 + r12 * s22;
            double q20 = r20 * s00 + r21 * s10 + r22 * s20, q21 = r20 * s01 + r21 * s11 + r22 * s21, q22 = r20 * s02 + r21 * s12 + r22 * s22;
            // Q Rᵀ
            return new Mat3(
                q00 * r00 + q01 * r01 + q02 * r02, q00 * r10 + q01 * r11 + q02 * r12, q00 * r20 + q01 * r21 + q02 * r22,
                q10 * r00 + q11 * r01 + q12 * r02, q10 * r10 + q11 * r11 + q12 * r12, q10 * r20 + q11 * r21 + q12 * r22,
                q20 * r00 + q21 * r01 + q22 * r02, q20 * r10 + q21 * r11 + q22 * r12, q20 * r20 + q21 * r21 + q22 * r22);
        }

        /// <summary>What <see cref="AlignedGradients"/> computes, with the operators: its reference
        /// (a test compares the two bit for bit).</summary>
        public Mat3 AlignedGradient(int j, Vec3[] shape, Mat3 rotation) => rotation * Gradient(j, shape) * rotation.Transpose();

        /// <summary>
        /// Equation (1) as a linear operator on the triangle's three vertices and its fourth:
        /// S_j = Ṽ V⁻¹ = Σₖ x̃ₖ cₖᵀ with c₂, c₃, c₄ the rows of V⁻¹ and c₁ = −(c₂ + c₃ + c₄), so
        /// column d of S_j is Σₖ cₖ[d] x̃ₖ. The correspondence solve takes the fourth vertex as an
        /// unknown too (Sumner &amp; Popović), which is what makes its smoothness term vanish at rest.
        /// </summary>
        public Vec3[] OperatorRows(int j)
        {
            var inv = InverseNeutralFrame[j];
            Vec3 r1 = inv.Row(0), r2 = inv.Row(1), r3 = inv.Row(2);
            return new[] { -(r1 + r2 + r3), r1, r2, r3 };
        }
    }
}
