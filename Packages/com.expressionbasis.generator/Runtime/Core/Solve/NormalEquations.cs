using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;
using CSparse;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Equations (9)/(10) as normal equations over the free vertices: (Gᵀ G)_ff x_f = G_fᵀ b − (Gᵀ G)_fp x_p.
    /// Built per triangle pair from the local 3×3 block K_kl = w gₖ·gₗ, never forming G itself, with w
    /// the pair's weight (<see cref="PairWeights"/>; a pair of weight 0 is left out).
    /// Target triangles with an identity weight (<see cref="TargetCoverage"/>) add the same block
    /// with the identity as the wanted gradient. The matrix depends on the target neutral, M, the
    /// coverage and the fixed set only, never on the expression.
    /// </summary>
    public sealed class NormalEquations
    {
        /// <summary>Column of each target vertex among the unknowns, −1 where it is fixed.</summary>
        public int[] Column { get; }
        public int FreeCount { get; }
        /// <summary>Upper triangle of (Gᵀ G)_ff, column-compressed, as CSparse's Cholesky takes it;
        /// null when no vertex is free.</summary>
        public CompressedColumnStorage<double> Matrix { get; }
        /// <summary>Per target triangle, the weight of its identity term (null: none).</summary>
        readonly double[] _identity;

        public NormalEquations(TargetGradientOperator op, TriangleMap map, double[] weight, FixedVertices fixedVertices,
                               double[] identityWeight = null)
        {
            _identity = identityWeight;
            int n = op.VertexCount;
            Column = new int[n];
            int free = 0;
            for (int v = 0; v < n; v++) Column[v] = fixedVertices.IsFixed(v) ? -1 : free++;
            FreeCount = free;
            int pairs = 0;
            for (int p = 0; p < map.Count; p++) if (weight[p] > 0) pairs++;
            if (identityWeight != null) foreach (double w in identityWeight) if (w > 0) pairs++;
            var coo = new CoordinateStorage<double>(free, free, 6 * pairs + free);
            for (int p = 0; p < map.Count; p++)
                if (weight[p] > 0) AddBlock(coo, op, map.Target[p], weight[p]);
            if (identityWeight != null)
                for (int t = 0; t < identityWeight.Length; t++)
                    if (identityWeight[t] > 0) AddBlock(coo, op, t, identityWeight[t]);
            // Every vertex fixed (no expression moves anything): nothing to solve.
            Matrix = free > 0 ? CompressedColumnStorage<double>.OfIndexed(coo, false) : null;
        }

        void AddBlock(CoordinateStorage<double> coo, TargetGradientOperator op, int t, double w)
        {
            var tri = op.Triangles;
            for (int k = 0; k < 3; k++)
            {
                int ck = Column[tri[3 * t + k]];
                if (ck < 0) continue;
                var gk = op.G[3 * t + k];
                for (int l = 0; l < 3; l++)
                {
                    int cl = Column[tri[3 * t + l]];
                    if (cl < ck) continue; // upper triangle only (fixed columns are −1)
                    coo.At(ck, cl, w * Vec3.Dot(gk, op.G[3 * t + l]));
                }
            }
        }

        /// <summary>
        /// Adds one expression's right-hand side for the three coordinates into rhs[0..2] (length
        /// FreeCount each): Σ over pairs of w gₖ · (row c of S), the identity terms' w gₖ · (row c
        /// of I), minus the coupling to fixed vertices at positions <paramref name="x"/>.
        /// </summary>
        public void AccumulateRightHandSide(TargetGradientOperator op, TriangleMap map, double[] weight,
                                            Mat3[] sourceGradient, Vec3[] x,
                                            double[] rx, double[] ry, double[] rz)
        {
            for (int p = 0; p < map.Count; p++)
            {
                double w = weight[p];
                if (!(w > 0)) continue;
                AddTriangle(op, map.Target[p], w, in sourceGradient[map.Source[p]], x, rx, ry, rz);
            }
            AddIdentityTriangles(op, x, rx, ry, rz);
        }

        /// <summary>
        /// As above with each pair's source gradient made as it is used (<see
        /// cref="SourceFrames.AlignedGradient"/>, R S Rᵀ with <paramref name="rotation"/>), for a
        /// map that uses each source triangle once (the same topology): the same sums, and no array
        /// of 52,000 gradients written and read back for each shape of the ICT head.
        /// </summary>
        public void AccumulateRightHandSide(TargetGradientOperator op, TriangleMap map, double[] weight,
                                            SourceFrames frames, Vec3[] shape, Mat3 rotation, Vec3[] x,
                                            double[] rx, double[] ry, double[] rz)
        {
            for (int p = 0; p < map.Count; p++)
            {
                double w = weight[p];
                if (!(w > 0)) continue;
                var gradient = frames.AlignedGradient(map.Source[p], shape, in rotation);
                AddTriangle(op, map.Target[p], w, in gradient, x, rx, ry, rz);
            }
            AddIdentityTriangles(op, x, rx, ry, rz);
        }

        /// <summary>The target triangles beyond the template's reach, each wanting the identity gradient.</summary>
        void AddIdentityTriangles(TargetGradientOperator op, Vec3[] x, double[] rx, double[] ry, double[] rz)
        {
            if (_identity == null) return;
            for (int t = 0; t < _identity.Length; t++)
                if (_identity[t] > 0) AddTriangle(op, t, _identity[t], in Identity, x, rx, ry, rz);
        }

        static readonly Mat3 Identity = Mat3.Identity;

        // The gradient by reference: a per-pair copy of 72 bytes and a delegate call per pair cost
        // more than the arithmetic (issue 10's source-gradients goal).
        void AddTriangle(TargetGradientOperator op, int t, double w, in Mat3 s, Vec3[] x, double[] rx, double[] ry, double[] rz)
        {
            var tri = op.Triangles;
            Vec3 s0 = s.Row(0), s1 = s.Row(1), s2 = s.Row(2);
            int v0 = tri[3 * t], v1 = tri[3 * t + 1], v2 = tri[3 * t + 2];
            int c0 = Column[v0], c1 = Column[v1], c2 = Column[v2];
            Vec3 g0 = op.G[3 * t], g1 = op.G[3 * t + 1], g2 = op.G[3 * t + 2];
            if (c0 >= 0) Add(rx, ry, rz, c0, w, g0, s0, s1, s2);
            if (c1 >= 0) Add(rx, ry, rz, c1, w, g1, s0, s1, s2);
            if (c2 >= 0) Add(rx, ry, rz, c2, w, g2, s0, s1, s2);
            if (c0 >= 0 && c1 >= 0 && c2 >= 0) return;
            // Move the fixed vertices' columns to the right-hand side:
            // for free corner k, subtract Σ over fixed corners l of w (gₖ·gₗ) xₗ.
            for (int k = 0; k < 3; k++)
            {
                int ck = Column[tri[3 * t + k]];
                if (ck < 0) continue;
                var gk = op.G[3 * t + k];
                for (int l = 0; l < 3; l++)
                {
                    int vl = tri[3 * t + l];
                    if (Column[vl] >= 0) continue;
                    double kl = w * Vec3.Dot(gk, op.G[3 * t + l]);
                    rx[ck] -= kl * x[vl].X;
                    ry[ck] -= kl * x[vl].Y;
                    rz[ck] -= kl * x[vl].Z;
                }
            }
        }

        static void Add(double[] rx, double[] ry, double[] rz, int c, double w, Vec3 g, Vec3 s0, Vec3 s1, Vec3 s2)
        {
            rx[c] += w * Vec3.Dot(g, s0);
            ry[c] += w * Vec3.Dot(g, s1);
            rz[c] += w * Vec3.Dot(g, s2);
        }
    }
}
