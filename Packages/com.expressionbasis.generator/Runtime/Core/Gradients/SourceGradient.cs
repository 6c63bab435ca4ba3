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
            var triangles = Triangles;
            var inverse = InverseNeutralFrame;
            var transpose = rotation.Transpose();
            int m = inverse.Length;
            if (into.Length < m) throw new System.ArgumentException($"room for {into.Length} gradients, {m} needed", nameof(into));
            for (int j = 0; j < m; j++)
            {
                if (needed != null && !needed[j]) continue;
                int t = 3 * j;
                var s = SourceGradient.Frame(shape[triangles[t]], shape[triangles[t + 1]], shape[triangles[t + 2]]) * inverse[j];
                into[j] = rotation * s * transpose;
            }
        }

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
