using ExpressionBasis.Geometry;

namespace ExpressionBasis.Gradients
{
    /// <summary>
    /// Equations (2)–(5): the target gradient as a linear operator on the unknown vertices.
    /// For target triangle j, W = [v2 − v1, v3 − v1] = Q R (thin QR) and W⁺ = R⁻¹ Qᵀ. The deformed
    /// gradient T_j = W̃ W⁺ = Σₖ x̃ₖ gⱼₖᵀ with gⱼ₂, gⱼ₃ the rows of W⁺ and gⱼ₁ = −(gⱼ₂ + gⱼ₃):
    /// row c of T_j is Σₖ x̃ₖ,c gⱼₖ. These g vectors are the 3-row block of G for triangle j.
    /// </summary>
    public sealed class TargetGradientOperator
    {
        /// <summary>g vectors, three per triangle: G[3 j + k] for the triangle's k-th vertex.</summary>
        public Vec3[] G { get; }
        public int[] Triangles { get; }
        /// <summary>False for triangles degenerate in the target neutral (zero area, or too thin:
        /// <see cref="Degeneracy"/>); they leave the sum.</summary>
        public bool[] Valid { get; }
        public int DegenerateCount { get; }
        public int VertexCount { get; }

        public TargetGradientOperator(Vec3[] neutral, int[] triangles, double lengthScale)
        {
            Triangles = triangles;
            VertexCount = neutral.Length;
            int m = triangles.Length / 3;
            G = new Vec3[3 * m];
            Valid = new bool[m];
            int degenerate = 0;
            for (int j = 0; j < m; j++)
            {
                var v1 = neutral[triangles[3 * j]];
                var v2 = neutral[triangles[3 * j + 1]];
                var v3 = neutral[triangles[3 * j + 2]];
                if (Degeneracy.IsDegenerate(v1, v2, v3, lengthScale) || !TryPseudoInverseRows(v2 - v1, v3 - v1, out var g2, out var g3))
                {
                    degenerate++;
                    continue;
                }
                G[3 * j] = -(g2 + g3);
                G[3 * j + 1] = g2;
                G[3 * j + 2] = g3;
                Valid[j] = true;
            }
            DegenerateCount = degenerate;
        }

        /// <summary>
        /// Equations (4)–(5): W = Q R by Gram–Schmidt on W's two columns (for a 3×2 matrix this is
        /// the thin QR, exactly, with no allocation; a library QR per triangle would allocate
        /// twice per triangle), then W⁺ = R⁻¹ Qᵀ, returned as its two rows.
        /// </summary>
        public static bool TryPseudoInverseRows(Vec3 w1, Vec3 w2, out Vec3 row1, out Vec3 row2)
        {
            double r11 = w1.Length;
            row1 = row2 = Vec3.Zero;
            if (!(r11 > 0)) return false;
            var q1 = w1 / r11;
            double r12 = Vec3.Dot(q1, w2);
            var u = w2 - r12 * q1;
            double r22 = u.Length;
            if (!(r22 > 0)) return false;
            var q2 = u / r22;
            // R⁻¹ = [[1/r11, −r12/(r11 r22)], [0, 1/r22]]; W⁺ = R⁻¹ Qᵀ.
            row1 = q1 / r11 - (r12 / (r11 * r22)) * q2;
            row2 = q2 / r22;
            return true;
        }

        /// <summary>T_j = Σₖ x̃ₖ gⱼₖᵀ for given vertex positions (the deformed target gradient).</summary>
        public Mat3 Apply(int j, Vec3[] x)
        {
            return Mat3.Outer(x[Triangles[3 * j]], G[3 * j]) + Mat3.Outer(x[Triangles[3 * j + 1]], G[3 * j + 1])
                 + Mat3.Outer(x[Triangles[3 * j + 2]], G[3 * j + 2]);
        }
    }
}
