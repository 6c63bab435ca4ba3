using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The linear part F of the affine map that best takes the aligned source onto the target over
    /// each target piece, in the frames of equation (1):
    /// F = argmin Σ wₚ ‖F V_s − V′_s‖²_F = (Σ wₚ V′_s V_sᵀ)(Σ wₚ V_s V_sᵀ)⁻¹ over the pairs of M whose
    /// target triangle is in the piece, V_s the aligned source triangle's frame, V′_s the same triangle
    /// deformed onto the target (the target itself for the same topology, the correspondence's fit
    /// across topologies) and wₚ the pairs' weights. One place for the anchors' motion
    /// (<see cref="DeformationTransfer"/>) and locality's template motion (<see cref="Locality"/>).
    /// </summary>
    public static class PieceDeformation
    {
        /// <summary>F per piece, indices 0 … <paramref name="pieces"/> − 1, and at index
        /// <paramref name="pieces"/> the fit over every pair (for vertices in no piece). A piece
        /// without a usable pair gets the identity.</summary>
        public static Mat3[] PerPiece(int[] piece, int pieces, int[] targetTriangles, Vec3[] alignedSource, Vec3[] deformedSource,
                                      int[] sourceTriangles, TriangleMap map, double[] weight)
        {
            var cross = new Mat3[pieces + 1];
            var gram = new Mat3[pieces + 1];
            for (int p = 0; p < map.Count; p++)
            {
                double w = weight[p];
                if (!(w > 0)) continue;
                int s = map.Source[p];
                int r = piece[targetTriangles[3 * map.Target[p]]];
                var v = SourceGradient.Frame(alignedSource, sourceTriangles, s);
                var vt = v.Transpose();
                var c = w * (SourceGradient.Frame(deformedSource, sourceTriangles, s) * vt);
                var g = w * (v * vt);
                if (r >= 0) { cross[r] += c; gram[r] += g; }
                cross[pieces] += c;
                gram[pieces] += g;
            }
            var f = new Mat3[pieces + 1];
            for (int r = 0; r <= pieces; r++)
                f[r] = gram[r].TryInvert(out var inv) ? cross[r] * inv : Mat3.Identity;
            return f;
        }
    }
}
