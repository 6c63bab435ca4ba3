using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Locality (issue 8): each output shape moves only where the template's (source's) shape
    /// moves. The least-squares solve spreads the gradient residual over the whole target, so a
    /// shape that moves the eyelid also moves the nose tip and the mouth corners a little, and a
    /// target with few fixed vertices (a face mask: no vertex that no shape moves) drifts as a
    /// whole with every shape.
    ///
    /// A post-solve per shape, with the one factorization untouched (the matrix is the same for
    /// every shape; nothing is re-solved):
    /// 1. The template's motion at each target vertex, t(v): the source displacement interpolated
    ///    at the vertex's corresponding source point (<see cref="VertexCorrespondence"/>; the
    ///    identity for the same topology), in the target's frame (the alignment's rotation and
    ///    scale), times the piece's source-to-target deformation F as the anchors move. r(v) = |t(v)| / max |t| is how much the template moves there, relative to the
    ///    shape's largest motion.
    /// 2. A falloff weight w(v) = smoothstep(<see cref="TransferOptions.LocalityStill"/>,
    ///    <see cref="TransferOptions.LocalityFull"/>, r(v)): 0 where the template is still, 1 where
    ///    it clearly moves, C¹ in between.
    /// 3. Drift: gradients fix a piece up to a translation, and a piece anchored at one vertex (a
    ///    face mask) takes its translation from that vertex alone, and the residual of the moving
    ///    region turns the rest about it. Per piece, the rigid motion Q (Kabsch) that best takes the
    ///    solved positions onto the wanted ones (neutral + t) over the still region, weights
    ///    (1 − w)·area, is applied to the whole piece. Its translation is exactly the choice of the
    ///    anchor's position for that shape (the solution is linear in it, and a translation is the
    ///    operator's null space): a correction through the one factorization at no cost; its rotation
    ///    changes no shape. The rotation is left out (the identity) where the still region is too
    ///    thin to fix one.
    /// 4. The output displacement is w·(Q x − x₀) + (1 − w)·t: the solve where the template moves,
    ///    the template's own (sub-tolerance) motion where it does not. Where the target is the
    ///    source (or a subdivision of it) the solve is t, Q is the identity and the output is unchanged.
    /// What this does not remove: on a mask the moving region's non-rigid difference from the same
    /// region of a whole head (the cut boundary is free in the least squares); measured on the sample
    /// 2–5% of the largest displacement, mean (3–8% without locality).
    /// Vertices without a corresponding source point keep the solve's displacement (moved by Q);
    /// pinned vertices stay exactly at the target neutral.
    /// </summary>
    public sealed class Locality
    {
        readonly Vec3[] _target;
        readonly Vec3[] _source;
        readonly IReadOnlyList<Vec3[]> _shapes;
        readonly VertexCorrespondence _vertices;
        readonly SimilarityTransform _align;
        readonly int[] _piece;
        readonly int _pieces;
        readonly double[] _area;
        readonly double _still, _full;

        readonly bool[] _pinned;
        readonly Mat3[] _deformation;
        readonly int[] _sampled;   // the source vertices the correspondence samples, increasing
        readonly int[] _compact;   // each correspondence entry's place in _sampled

        /// <param name="piece">Each target vertex's piece (−1: isolated), as <see cref="FixedVertices.Piece"/>.</param>
        /// <param name="pinned">Vertices held at the target neutral (pinning): left exactly there.</param>
        /// <param name="alignedSource">The source neutral in the target's frame; with
        /// <paramref name="deformedSource"/>, <paramref name="map"/> and <paramref name="weight"/> it gives each
        /// piece's deformation F from the source to the target, which scales the template's motion
        /// as it scales the anchors' (a target twice the size moves twice as far).</param>
        public Locality(Vec3[] target, int[] targetTriangles, Vec3[] source, IReadOnlyList<Vec3[]> shapes,
                        VertexCorrespondence vertices, SimilarityTransform align, int[] piece, int pieces, bool[] pinned,
                        Vec3[] alignedSource, Vec3[] deformedSource, int[] sourceTriangles, TriangleMap map, double[] weight,
                        double still, double full)
        {
            _target = target;
            _source = source;
            _shapes = shapes;
            _vertices = vertices;
            _align = align ?? SimilarityTransform.Identity;
            _piece = piece;
            _pieces = pieces;
            _pinned = pinned;
            _area = VertexAreas(target, targetTriangles);
            _still = still;
            _full = Math.Max(full, still);
            _deformation = PieceDeformation.PerPiece(piece, pieces, targetTriangles, alignedSource, deformedSource, sourceTriangles, map, weight);
            // The template's displacement is read at the sampled source vertices only, gathered
            // once per shape in source order into one compact array (a third of a head's vertices
            // for a face), not twice per entry from two whole-head arrays at random.
            var place = new int[source.Length];
            for (int i = 0; i < place.Length; i++) place[i] = -1;
            foreach (int s in vertices.SourceVertex) place[s] = 0;
            var sampled = new List<int>();
            for (int s = 0; s < place.Length; s++)
                if (place[s] == 0) { place[s] = sampled.Count; sampled.Add(s); }
            _sampled = sampled.ToArray();
            _compact = new int[vertices.SourceVertex.Length];
            for (int k = 0; k < _compact.Length; k++) _compact[k] = place[vertices.SourceVertex[k]];
        }

        /// <summary>One thread's working memory for <see cref="Apply(Vec3[], int, Scratch)"/>, reused from shape to shape.</summary>
        public sealed class Scratch
        {
            internal readonly Vec3[] Motion, Displacement;
            internal readonly double[] Weight;
            internal Scratch(int targetVertices, int sampledVertices)
            {
                Motion = new Vec3[targetVertices];
                Weight = new double[targetVertices];
                Displacement = new Vec3[sampledVertices];
            }
        }

        public Scratch NewScratch() => new Scratch(_target.Length, _sampled.Length);

        /// <summary>The template's motion at every target vertex, in the target's frame (zero where
        /// a vertex has no corresponding source point).</summary>
        public static Vec3[] TemplateMotion(VertexCorrespondence vertices, Vec3[] source, Vec3[] shape, SimilarityTransform align)
        {
            var t = new Vec3[vertices.TargetVertexCount];
            var start = vertices.Start;
            var sv = vertices.SourceVertex;
            var sw = vertices.Weight;
            for (int v = 0; v < t.Length; v++)
            {
                var sum = Vec3.Zero;
                for (int k = start[v]; k < start[v + 1]; k++) sum += sw[k] * (shape[sv[k]] - source[sv[k]]);
                t[v] = align.ApplyToVector(sum);
            }
            return t;
        }

        /// <summary>smoothstep(still, full, r): 0 at or below <paramref name="still"/>, 1 at or above <paramref name="full"/>.</summary>
        public static double Weight(double r, double still, double full)
        {
            if (r <= still) return 0;
            if (r >= full) return 1;
            double s = (r - still) / (full - still);
            return s * s * (3 - 2 * s);
        }

        /// <summary>Applies locality in place to one shape's solved positions <paramref name="x"/>.
        /// Each pass over the vertices does all it can (the template's motion and its largest; the
        /// weights and the still region's centroids; its covariances; the output): it runs for
        /// every shape of every transfer (issue 8's speed goal).</summary>
        public void Apply(Vec3[] x, int e) => Apply(x, e, NewScratch());

        /// <inheritdoc cref="Apply(Vec3[], int)"/>
        public void Apply(Vec3[] x, int e, Scratch scratch)
        {
            int n = _target.Length;
            var start = _vertices.Start;
            var sourceWeight = _vertices.Weight;
            // 1. t(v), the template's motion in the target's frame (as TemplateMotion) times the
            // piece's F, and |t(v)|.
            var shape = _shapes[e];
            var displacement = scratch.Displacement;
            for (int c = 0; c < _sampled.Length; c++) displacement[c] = shape[_sampled[c]] - _source[_sampled[c]];
            var t = scratch.Motion;
            var length = scratch.Weight;
            double max = 0;
            for (int v = 0; v < n; v++)
            {
                var sum = Vec3.Zero;
                for (int k = start[v]; k < start[v + 1]; k++) sum += sourceWeight[k] * displacement[_compact[k]];
                var tv = _deformation[_piece[v] >= 0 ? _piece[v] : _pieces] * _align.ApplyToVector(sum);
                t[v] = tv;
                double l = tv.Length;
                length[v] = l;
                if (l > max) max = l;
            }

            // 2. The weights (into `length`), and per piece the centroids of the solved and the
            // wanted positions (neutral + t) over the still region, weights (1 − w)·area.
            var w = length;
            var moved = new Vec3[_pieces];
            var wanted = new Vec3[_pieces];
            var mass = new double[_pieces];
            var moving = new bool[_pieces];
            for (int v = 0; v < n; v++)
            {
                bool corresponded = start[v + 1] != start[v];
                double wv = !corresponded ? 1 : max > 0 ? Weight(length[v] / max, _still, _full) : 0;
                w[v] = wv;
                int r = _piece[v];
                if (r < 0) continue;
                if (wv > 0) moving[r] = true;
                if (!corresponded) continue;
                double a = (1 - wv) * _area[v];
                if (!(a > 0)) continue;
                moved[r] += a * x[v];
                wanted[r] += a * (_target[v] + t[v]);
                mass[r] += a;
            }
            for (int r = 0; r < _pieces; r++)
                if (mass[r] > 0) { moved[r] /= mass[r]; wanted[r] /= mass[r]; }

            // 3. The covariances about the centroids, then the best rotation per piece. A piece that
            // is still throughout (w = 0: the output is t whatever Q) needs no fit.
            var cov = new Mat3[_pieces];
            var spread = new Mat3[_pieces];
            for (int v = 0; v < n; v++)
            {
                int r = _piece[v];
                if (r < 0 || !moving[r] || !(mass[r] > 0) || start[v + 1] == start[v]) continue;
                double a = (1 - w[v]) * _area[v];
                if (!(a > 0)) continue;
                var q = x[v] - moved[r];
                cov[r] += a * Mat3.Outer(_target[v] + t[v] - wanted[r], q);
                spread[r] += a * Mat3.Outer(q, q);
            }
            var rotation = new Mat3[_pieces];
            for (int r = 0; r < _pieces; r++)
                rotation[r] = moving[r] && mass[r] > 0 ? BestRotation(cov[r], spread[r]) : Mat3.Identity;

            // 4. The output: w·(Q x − x₀) + (1 − w)·t.
            for (int v = 0; v < n; v++)
            {
                if (_pinned[v]) continue; // held at the target neutral, exactly
                int r = _piece[v];
                var p = x[v];
                if (r >= 0 && mass[r] > 0) p = rotation[r] * (p - moved[r]) + wanted[r];
                var d = p - _target[v];
                x[v] = _target[v] + w[v] * d + (1 - w[v]) * t[v];
            }
        }

        /// <summary>
        /// The rotation R maximising tr(Rᵀ C), C = Σ a p qᵀ (wanted p, solved q, both about their
        /// centroids): the best rotation taking q onto p (Horn's quaternion method: the eigenvector of
        /// the largest eigenvalue of a symmetric 4×4, by Jacobi). The identity where the still region
        /// is too thin to fix one: the sum of the principal 2×2 minors of its spread S = Σ a q qᵀ
        /// (about λ₁λ₂, the two largest principal values) under 1e-6 of tr(S)².
        /// </summary>
        public static Mat3 BestRotation(Mat3 cov, Mat3 spread)
        {
            double tr = spread[0, 0] + spread[1, 1] + spread[2, 2];
            double minors = spread[0, 0] * spread[1, 1] - spread[0, 1] * spread[1, 0]
                          + spread[0, 0] * spread[2, 2] - spread[0, 2] * spread[2, 0]
                          + spread[1, 1] * spread[2, 2] - spread[1, 2] * spread[2, 1];
            if (!(tr > 0) || minors < 1e-6 * tr * tr) return Mat3.Identity;
            // S_ab = Σ q_a p_b = C[b, a].
            double sxx = cov[0, 0], sxy = cov[1, 0], sxz = cov[2, 0];
            double syx = cov[0, 1], syy = cov[1, 1], syz = cov[2, 1];
            double szx = cov[0, 2], szy = cov[1, 2], szz = cov[2, 2];
            var n = new double[4, 4]
            {
                { sxx + syy + szz, syz - szy, szx - sxz, sxy - syx },
                { syz - szy, sxx - syy - szz, sxy + syx, szx + sxz },
                { szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy },
                { sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz },
            };
            var q = LargestEigenvector4(n);
            double w = q[0], x = q[1], y = q[2], z = q[3];
            double norm = Math.Sqrt(w * w + x * x + y * y + z * z);
            if (!(norm > 0)) return Mat3.Identity;
            w /= norm; x /= norm; y /= norm; z /= norm;
            return new Mat3(
                1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
                2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y));
        }

        /// <summary>Cyclic Jacobi on a symmetric 4×4 (overwritten): the eigenvector of the largest eigenvalue.</summary>
        static double[] LargestEigenvector4(double[,] a)
        {
            var v = new double[4, 4];
            for (int i = 0; i < 4; i++) v[i, i] = 1;
            for (int sweep = 0; sweep < 50; sweep++)
            {
                double off = 0, diag = 0;
                for (int i = 0; i < 4; i++)
                {
                    diag += a[i, i] * a[i, i];
                    for (int j = i + 1; j < 4; j++) off += a[i, j] * a[i, j];
                }
                if (off <= 1e-30 * diag || off == 0) break;
                for (int p = 0; p < 3; p++)
                    for (int r = p + 1; r < 4; r++)
                    {
                        if (a[p, r] == 0) continue;
                        double theta = (a[r, r] - a[p, p]) / (2 * a[p, r]);
                        double t = Math.Sign(theta) / (Math.Abs(theta) + Math.Sqrt(theta * theta + 1));
                        if (theta == 0) t = 1;
                        double c = 1 / Math.Sqrt(t * t + 1), s = t * c;
                        for (int k = 0; k < 4; k++)
                        {
                            double akp = a[k, p], akr = a[k, r];
                            a[k, p] = c * akp - s * akr;
                            a[k, r] = s * akp + c * akr;
                        }
                        for (int k = 0; k < 4; k++)
                        {
                            double apk = a[p, k], ark = a[r, k];
                            a[p, k] = c * apk - s * ark;
                            a[r, k] = s * apk + c * ark;
                        }
                        for (int k = 0; k < 4; k++)
                        {
                            double vkp = v[k, p], vkr = v[k, r];
                            v[k, p] = c * vkp - s * vkr;
                            v[k, r] = s * vkp + c * vkr;
                        }
                    }
            }
            int best = 0;
            for (int i = 1; i < 4; i++) if (a[i, i] > a[best, best]) best = i;
            return new[] { v[0, best], v[1, best], v[2, best], v[3, best] };
        }

        /// <summary>A third of the area of the triangles around each vertex.</summary>
        public static double[] VertexAreas(Vec3[] p, int[] triangles)
        {
            var area = new double[p.Length];
            for (int i = 0; i + 2 < triangles.Length; i += 3)
            {
                int a = triangles[i], b = triangles[i + 1], c = triangles[i + 2];
                double third = Vec3.Cross(p[b] - p[a], p[c] - p[a]).Length / 6;
                if (!(third > 0) || double.IsInfinity(third)) continue;
                area[a] += third;
                area[b] += third;
                area[c] += third;
            }
            return area;
        }
    }

    /// <summary>The locality figures of one shape (issue 8), as the tests and the report measure them.</summary>
    public sealed class LocalityFigures
    {
        /// <summary>Share of the target's area (vertex areas) moving by more than
        /// <see cref="LocalityMeasure.MovingShare"/> of the output's largest displacement.</summary>
        public double MovingShare { get; set; }
        /// <summary>The same share of the target's area for the template's motion read at each
        /// target vertex: what the output should match.</summary>
        public double TemplateMovingShare { get; set; }
        /// <summary>Largest output displacement where the template is still (its motion at most
        /// <see cref="LocalityMeasure.StillShare"/> of its largest), over the output's largest.</summary>
        public double StillRegionMax { get; set; }
        public double Ratio => TemplateMovingShare > 0 ? MovingShare / TemplateMovingShare : MovingShare > 0 ? double.PositiveInfinity : 1;
    }

    public static class LocalityMeasure
    {
        /// <summary>Threshold of "moving", relative to the shape's largest displacement.</summary>
        public const double MovingShare = 0.05;
        /// <summary>Threshold of the template's still region, relative to its largest motion.</summary>
        public const double StillShare = 0.01;

        /// <summary>Share of the area (<paramref name="area"/> per vertex) whose displacement exceeds
        /// <paramref name="threshold"/> of the largest.</summary>
        public static double Share(Vec3[] displacement, double[] area, double threshold = MovingShare)
        {
            double max = 0;
            foreach (var d in displacement) max = Math.Max(max, d.Length);
            double moving = 0, total = 0;
            for (int v = 0; v < displacement.Length; v++)
            {
                total += area[v];
                if (max > 0 && displacement[v].Length > threshold * max) moving += area[v];
            }
            return total > 0 ? moving / total : 0;
        }

        /// <summary>The figures of one output shape <paramref name="x"/> on <paramref name="target"/>,
        /// against the template's motion <paramref name="template"/> read at each target vertex.</summary>
        public static LocalityFigures Measure(Vec3[] x, Vec3[] target, int[] targetTriangles, Vec3[] template)
        {
            var area = Locality.VertexAreas(target, targetTriangles);
            var d = new Vec3[x.Length];
            for (int v = 0; v < x.Length; v++) d[v] = x[v] - target[v];
            double max = 0, templateMax = 0;
            for (int v = 0; v < x.Length; v++)
            {
                max = Math.Max(max, d[v].Length);
                templateMax = Math.Max(templateMax, template[v].Length);
            }
            double still = 0;
            for (int v = 0; v < x.Length; v++)
                if (template[v].Length <= StillShare * templateMax) still = Math.Max(still, d[v].Length);
            return new LocalityFigures
            {
                MovingShare = Share(d, area),
                TemplateMovingShare = Share(template, area),
                StillRegionMax = max > 0 ? still / max : 0,
            };
        }
    }
}
