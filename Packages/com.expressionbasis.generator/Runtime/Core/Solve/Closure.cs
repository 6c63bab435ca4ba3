using System;
using System.Collections.Generic;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using MathNet.Numerics.LinearAlgebra;

namespace ExpressionBasis.Solve
{
    /// <summary>What closure did in one transfer (<see cref="TransferResult.Closure"/>).</summary>
    public sealed class ClosureReport
    {
        /// <summary>Per shape: the source contact pairs found (<see cref="ContactPairs"/>).</summary>
        public List<ContactPair>[] Pairs { get; set; }
        /// <summary>Per shape: how many of them became constraints on the target (a pair whose two
        /// target points are fixed vertices only, or coincide, cannot be moved and is left out).</summary>
        public int[] ConstraintCounts { get; set; }
        /// <summary>Distinct constraint rows over all shapes: the solves of K⁻¹ Cᵀ it took.</summary>
        public int RowCount { get; set; }
        /// <summary>Seconds: the transfer's wait for the pairs and their mapping onto the target
        /// (the search runs beside the target's setup where more than one thread is allowed,
        /// <see cref="OverlappedContactSearch"/>), and the constrained correction.</summary>
        public double PlanSeconds { get; set; }
        /// <summary>Seconds of contact search work, summed over the threads that did it (much of it
        /// beside the setup, so not all of it in <see cref="PlanSeconds"/>).</summary>
        public double SearchSeconds { get; set; }
        public double SolveSeconds { get; set; }
        /// <summary>Per shape with constraints: target vertices that pass through another piece's
        /// surface (<see cref="PassThrough"/>) where the template's vertices they sit on do not, and
        /// how many of the source vertices those target vertices sit on do pass through in the
        /// template too (the ICT head's layers — lashes, occlusion — pass through each other in a
        /// blink); 0 for the other shapes.</summary>
        public int[] PassThroughTarget { get; set; }
        public int[] PassThroughTemplate { get; set; }
        /// <summary>Per shape: of <see cref="PassThroughTarget"/>, the vertices moved back in front
        /// (<see cref="PassThrough.PushOut"/>), and those that still pass through after it.</summary>
        public int[] PassThroughPushed { get; set; }
        public int[] PassThroughLeft { get; set; }
        public double CheckSeconds { get; set; }
    }

    /// <summary>
    /// Closure (issue 8): what meets on the template meets on the target. For each shape the
    /// source contact pairs (a, b) (<see cref="ContactPairs"/>) are mapped to the target — each
    /// source vertex to the target surface point nearest to it on the fitted source, near where
    /// M puts it (<see cref="ContactTargets"/>; with the same topology, the vertex itself), a
    /// barycentric combination of three target vertices — and the transfer is solved with the
    /// linear equality constraints p_a(x) − p_b(x) = d, d the template's residual gap in the
    /// shape scaled by the ratio of the target's neutral gap to the source's. Lagrange
    /// multipliers on the one factorization of K = (Gᵀ G)_ff: with x₀ = K⁻¹ r the unconstrained
    /// solution, Z = K⁻¹ Cᵀ (one solve per distinct row over all shapes; the same for x, y, z),
    /// the constrained minimiser is x = x₀ + Z_e μ with (C_e Z_e) μ = d − C_e x₀, a dense k × k
    /// system per shape e on its own rows.
    /// </summary>
    public sealed class Closure
    {
        // Constraint rows over target vertices: row i is Σ Coefficient[j] x[Vertex[j]], j in Start[i]..Start[i+1].
        readonly List<int> _start = new List<int> { 0 };
        readonly List<int> _vertex = new List<int>();
        readonly List<double> _coefficient = new List<double>();
        readonly List<double> _scale = new List<double>(); // |target neutral gap| / |aligned source neutral gap|
        readonly List<double> _gap = new List<double>();   // |target neutral gap|
        readonly List<(int a, int b)> _pair = new List<(int, int)>();
        readonly int[][] _shapeRows;
        readonly Vec3[][] _shapeOffsets;
        public ClosureReport Report { get; } = new ClosureReport();

        Closure(int shapeCount)
        {
            _shapeRows = new int[shapeCount][];
            _shapeOffsets = new Vec3[shapeCount][];
        }

        /// <summary>Source vertices of the triangles M pairs with the target; null for the same
        /// topology (every vertex is its own partner).</summary>
        static bool[] TransferredSourceVertices(TransferInput input)
        {
            if (input.Map == null || input.Map.IsIdentity) return null;
            var used = new bool[input.SourceNeutral.Length];
            var t = input.SourceTriangles;
            foreach (int s in input.Map.Source)
            {
                used[t[3 * s]] = true;
                used[t[3 * s + 1]] = true;
                used[t[3 * s + 2]] = true;
            }
            return used;
        }

        /// <summary>The contact search over the source (<see cref="OverlappedContactSearch"/> runs it
        /// for every shape). Only the source pieces that are transferred (a triangle of theirs is in
        /// M) can close anything on the target: a left-out piece (teeth, eyeballs, lashes without
        /// markers) has no place there, and its contacts mapped to the nearest target surface would
        /// pull the face.</summary>
        internal static ContactSearch NewContactSearch(TransferInput input, ClosureOptions options) =>
            new ContactSearch(input.SourceNeutral, input.SourceTriangles, options, TransferredSourceVertices(input));

        /// <summary>Maps every shape's contact pairs (<paramref name="search"/>, joined here) onto the target.</summary>
        internal static Closure Plan(TransferInput input, OverlappedContactSearch search, SimilarityTransform align, bool[] usedTargetTriangle)
        {
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var shapes = input.SourceShapes;
            var source = input.SourceNeutral;
            var closure = new Closure(shapes.Count);
            var pairs = search.Join();
            closure.Report.SearchSeconds = search.WorkSeconds;
            closure.Report.Pairs = pairs;
            closure.Report.ConstraintCounts = new int[shapes.Count];

            // Each source vertex of a pair: a point on the target.
            var pairVertices = new HashSet<int>();
            foreach (var list in pairs)
                foreach (var p in list) { pairVertices.Add(p.A); pairVertices.Add(p.B); }
            var point = ContactTargets.Find(input, align, usedTargetTriangle, pairVertices);
            (int[] v, double[] w) TargetPoint(int s) => point[s];

            var rowOf = new Dictionary<(int, int), int>();
            var target = input.TargetNeutral;
            for (int e = 0; e < shapes.Count; e++)
            {
                var rows = new List<int>();
                var offsets = new List<Vec3>();
                foreach (var p in pairs[e])
                {
                    if (!rowOf.TryGetValue((p.A, p.B), out int row))
                    {
                        row = -1;
                        var pa = TargetPoint(p.A);
                        var pb = TargetPoint(p.B);
                        if (pa.v != null && pb.v != null)
                        {
                            Vec3 gapT = Vec3.Zero;
                            for (int k = 0; k < pa.v.Length; k++) gapT += pa.w[k] * target[pa.v[k]];
                            for (int k = 0; k < pb.v.Length; k++) gapT -= pb.w[k] * target[pb.v[k]];
                            double gapS = align.ApplyToVector(source[p.A] - source[p.B]).Length;
                            if (gapT.Length > 0 && gapS > 0)
                            {
                                row = closure._pair.Count;
                                closure._pair.Add((p.A, p.B));
                                closure._scale.Add(gapT.Length / gapS);
                                closure._gap.Add(gapT.Length);
                                for (int k = 0; k < pa.v.Length; k++) { closure._vertex.Add(pa.v[k]); closure._coefficient.Add(pa.w[k]); }
                                for (int k = 0; k < pb.v.Length; k++) { closure._vertex.Add(pb.v[k]); closure._coefficient.Add(-pb.w[k]); }
                                closure._start.Add(closure._vertex.Count);
                            }
                        }
                        rowOf[(p.A, p.B)] = row;
                    }
                    if (row < 0) continue;
                    rows.Add(row);
                    offsets.Add(closure._scale[row] * align.ApplyToVector(shapes[e][p.A] - shapes[e][p.B]));
                }
                closure._shapeRows[e] = rows.ToArray();
                closure._shapeOffsets[e] = offsets.ToArray();
            }
            closure.Report.PlanSeconds = clock.Elapsed.TotalSeconds;
            return closure;
        }

        /// <summary>
        /// Between the two halves of the solve: <paramref name="columns"/> (3 per shape, over the
        /// free vertices of <paramref name="normal"/>) hold y = L⁻¹ P r, the forward half
        /// (<see cref="FactoredSystem.ForwardInPlace"/>), and leave with y + W_e μ, so that the
        /// backward half gives every shape's solution with its contact rows met;
        /// <paramref name="fixedPositions"/> gives each shape's fixed vertices.
        /// <para>With K = Pᵀ L Lᵀ P and W = L⁻¹ P C_eᵀ (a sparse forward solve per row, over its
        /// reach in the elimination tree), C_e K⁻¹ C_eᵀ = Wᵀ W and C_e x₀ = Wᵀ y, so the
        /// Lagrange system (C_e K⁻¹ C_eᵀ) μ = d − C_e x₀ and the correction x = x₀ + K⁻¹ C_eᵀ μ =
        /// Pᵀ L⁻ᵀ (y + W μ) cost no solve beyond the one every shape has anyway.</para>
        /// </summary>
        public void Apply(FactoredSystem system, NormalEquations normal, double[][] columns, Vec3[][] fixedPositions, ParallelOptions parallel)
        {
            var clock = System.Diagnostics.Stopwatch.StartNew();
            int rowCount = _pair.Count;
            var col = normal.Column;
            // Each row over the free columns (a row with no free vertex cannot be moved), then W_i.
            var live = new bool[rowCount];
            var liveRows = new List<int>(rowCount);
            var rowIndex = new List<int[]>(rowCount);
            var rowValue = new List<double[]>(rowCount);
            var index = new List<int>(6);
            var value = new List<double>(6);
            for (int i = 0; i < rowCount && system.Size > 0; i++)
            {
                index.Clear();
                value.Clear();
                for (int j = _start[i]; j < _start[i + 1]; j++)
                {
                    int f = col[_vertex[j]];
                    if (f < 0) continue;
                    index.Add(f);
                    value.Add(_coefficient[j]);
                }
                if (index.Count == 0) continue;
                live[i] = true;
                liveRows.Add(i);
                rowIndex.Add(index.ToArray());
                rowValue.Add(value.ToArray());
            }
            var w = new (int[] index, double[] value)[rowCount];
            if (liveRows.Count > 0)
            {
                var solved = system.Factor.ForwardSparse(rowIndex.ToArray(), rowValue.ToArray(), parallel);
                for (int k = 0; k < liveRows.Count; k++) w[liveRows[k]] = solved[k];
            }
            Report.RowCount = liveRows.Count;

            // Each shape's live rows, and the Gram of each shape that alone is more than a thread's
            // share of all the shapes' Gram work (mouthClose: 224 of the ICT head's 613 rows, about
            // 70% of that work), its rows shared out among the threads first: one thread on it
            // while the others finished the small shapes left them idle.
            int shapeCount = _shapeRows.Length;
            var shapeRowsLive = new List<int>[shapeCount];
            var shapeOffsetsLive = new List<Vec3>[shapeCount];
            double work = 0;
            for (int e = 0; e < shapeCount; e++)
            {
                var rows = shapeRowsLive[e] = new List<int>();
                var offsets = shapeOffsetsLive[e] = new List<Vec3>();
                for (int k = 0; k < _shapeRows[e].Length; k++)
                {
                    int r = _shapeRows[e][k];
                    if (!live[r]) continue;
                    rows.Add(r);
                    offsets.Add(_shapeOffsets[e][k]);
                }
                Report.ConstraintCounts[e] = rows.Count;
                work += (double)rows.Count * rows.Count;
            }
            int threads = parallel.MaxDegreeOfParallelism > 0 ? parallel.MaxDegreeOfParallelism : Environment.ProcessorCount;
            var grams = new double[shapeCount][];
            for (int e = 0; e < shapeCount && threads > 1; e++)
            {
                double m = shapeRowsLive[e].Count;
                if (m * m * threads > work) grams[e] = Gram(RowsOf(shapeRowsLive[e], w), system.Size, parallel, threads);
            }

            Parallel.For(0, shapeCount, parallel, e =>
            {
                var rows = shapeRowsLive[e];
                var offsets = shapeOffsetsLive[e];
                int m = rows.Count;
                if (m == 0) return;
                // A = Wᵀ W = C_e K⁻¹ C_eᵀ (symmetric positive semi-definite), a small ridge for repeated rows.
                var gram = grams[e] ?? Gram(RowsOf(rows, w), system.Size);
                var a = Matrix<double>.Build.Dense(m, m);
                double trace = 0;
                for (int i = 0; i < m; i++)
                    for (int j = 0; j <= i; j++)
                    {
                        double g = gram[i * m + j];
                        a[i, j] = a[j, i] = g;
                        if (i == j) trace += g;
                    }
                for (int i = 0; i < m; i++) a[i, i] += 1e-10 * trace / m;
                var lu = a.LU();
                var x = fixedPositions[e];
                for (int c = 0; c < 3; c++)
                {
                    var y = columns[3 * e + c];
                    var rhs = Vector<double>.Build.Dense(m);
                    for (int i = 0; i < m; i++)
                    {
                        int r = rows[i];
                        var (index, value) = w[r];
                        double current = 0; // C_i x: the free part Wᵢᵀ y, the fixed part from x
                        for (int q = 0; q < index.Length; q++) current += value[q] * y[index[q]];
                        for (int j = _start[r]; j < _start[r + 1]; j++)
                            if (col[_vertex[j]] < 0) current += _coefficient[j] * x[_vertex[j]][c];
                        rhs[i] = offsets[i][c] - current;
                    }
                    var mu = lu.Solve(rhs);
                    for (int i = 0; i < m; i++)
                    {
                        double weight = mu[i];
                        var (index, value) = w[rows[i]];
                        for (int q = 0; q < index.Length; q++) y[index[q]] += weight * value[q];
                    }
                }
            });
            Report.SolveSeconds = clock.Elapsed.TotalSeconds;
        }

        /// <summary>
        /// The lower triangle of Wᵀ W (row i, column j ≤ i at [i·m + j]) for sparse W_i: W_i
        /// scattered once into a dense column, and its dot products with four W_j at a time, each
        /// summed in its own entries' order (so the same bits as one at a time); four sums side by
        /// side keep the processor busy where one waits for each addition before the next.
        /// </summary>
        static double[] Gram((int[] index, double[] value)[] rows, int size)
        {
            var gram = new double[rows.Length * rows.Length];
            GramRows(rows, new double[size], gram, 0, 1);
            return gram;
        }

        /// <summary>The same, its rows shared out among <paramref name="threads"/> (row i to the
        /// i mod threads'th: the rows grow longer down the triangle), each entry computed as above.</summary>
        static double[] Gram((int[] index, double[] value)[] rows, int size, ParallelOptions parallel, int threads)
        {
            var gram = new double[rows.Length * rows.Length];
            Parallel.For(0, threads, parallel, p => GramRows(rows, new double[size], gram, p, threads));
            return gram;
        }

        static (int[] index, double[] value)[] RowsOf(List<int> rows, (int[] index, double[] value)[] w)
        {
            var result = new (int[] index, double[] value)[rows.Count];
            for (int i = 0; i < result.Length; i++) result[i] = w[rows[i]];
            return result;
        }

        /// <summary>Rows first, first + step, … of the lower triangle of Wᵀ W into <paramref name="gram"/>;
        /// <paramref name="dense"/>: zeros of the system's size, left so.</summary>
        static void GramRows((int[] index, double[] value)[] rows, double[] dense, double[] gram, int first, int step)
        {
            int m = rows.Length;
            for (int i = first; i < m; i += step)
            {
                var (index, value) = rows[i];
                for (int q = 0; q < index.Length; q++) dense[index[q]] = value[q];
                int j = 0;
                for (; j + 3 <= i; j += 4)
                {
                    var (i0, v0) = rows[j];
                    var (i1, v1) = rows[j + 1];
                    var (i2, v2) = rows[j + 2];
                    var (i3, v3) = rows[j + 3];
                    int common = Math.Min(Math.Min(i0.Length, i1.Length), Math.Min(i2.Length, i3.Length));
                    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
                    for (int q = 0; q < common; q++)
                    {
                        s0 += dense[i0[q]] * v0[q];
                        s1 += dense[i1[q]] * v1[q];
                        s2 += dense[i2[q]] * v2[q];
                        s3 += dense[i3[q]] * v3[q];
                    }
                    for (int q = common; q < i0.Length; q++) s0 += dense[i0[q]] * v0[q];
                    for (int q = common; q < i1.Length; q++) s1 += dense[i1[q]] * v1[q];
                    for (int q = common; q < i2.Length; q++) s2 += dense[i2[q]] * v2[q];
                    for (int q = common; q < i3.Length; q++) s3 += dense[i3[q]] * v3[q];
                    gram[i * m + j] = s0;
                    gram[i * m + j + 1] = s1;
                    gram[i * m + j + 2] = s2;
                    gram[i * m + j + 3] = s3;
                }
                for (; j <= i; j++)
                {
                    var (jIndex, jValue) = rows[j];
                    double s = 0;
                    for (int q = 0; q < jIndex.Length; q++) s += dense[jIndex[q]] * jValue[q];
                    gram[i * m + j] = s;
                }
                for (int q = 0; q < index.Length; q++) dense[index[q]] = 0;
            }
        }

        /// <summary>
        /// For each shape that closure constrained: the target's vertices that pass through another
        /// piece's surface (<see cref="PassThrough"/>) where none of the source vertices they sit on
        /// does in the template (closure made the lids meet, but over an eyeball further forward
        /// than the template's they pass through it), pushed back in front of it; a warning names
        /// the shape where some still pass through after that.
        /// </summary>
        public void CheckPassThrough(TransferResult result, TransferInput input, FixedVertices fixedVertices, VertexCorrespondence vertices, bool[] sourceUsed,
                                     ClosureOptions options, double sourceDiagonal, double targetDiagonal, ParallelOptions parallel)
        {
            var clock = System.Diagnostics.Stopwatch.StartNew();
            int shapes = _shapeRows.Length;
            Report.PassThroughTarget = new int[shapes];
            Report.PassThroughTemplate = new int[shapes];
            Report.PassThroughPushed = new int[shapes];
            Report.PassThroughLeft = new int[shapes];
            bool any = false;
            for (int e = 0; e < shapes; e++) any |= Report.ConstraintCounts[e] > 0;
            if (!any || fixedVertices.ComponentCount < 2) { Report.CheckSeconds = clock.Elapsed.TotalSeconds; return; }
            var onTarget = new PassThrough(input.TargetNeutral, input.TargetTriangles, fixedVertices.Piece, fixedVertices.ComponentCount);
            PassThrough onSource = null;
            var sourceLock = new object();
            Parallel.For(0, shapes, parallel, e =>
            {
                if (Report.ConstraintCounts[e] == 0) return;
                var target = onTarget.Flags(result.Shapes[e], options.MovedTolerance * targetDiagonal, strict: true, AroundContacts(e, input.TargetNeutral));
                if (target == null) return;
                lock (sourceLock)
                    if (onSource == null)
                    {
                        var piece = MeshAdjacency.Pieces(input.SourceNeutral.Length, input.SourceTriangles, sourceUsed, out int pieces);
                        onSource = new PassThrough(input.SourceNeutral, input.SourceTriangles, piece, pieces);
                    }
                // The template only where a flagged target vertex sits on the source.
                var sample = new HashSet<int>();
                for (int v = 0; v < target.Length; v++)
                    if (target[v])
                        for (int k = vertices.Start[v]; k < vertices.Start[v + 1]; k++)
                            if (vertices.Weight[k] > 0) sample.Add(vertices.SourceVertex[k]);
                var template = onSource.Flags(input.SourceShapes[e], options.MovedTolerance * sourceDiagonal, strict: false, new List<int>(sample));
                int count = 0, templateCount = 0; // the template's among the sampled vertices
                if (template != null) foreach (bool f in template) if (f) templateCount++;
                var push = new bool[target.Length];
                for (int v = 0; v < target.Length; v++)
                {
                    if (!target[v]) continue;
                    bool also = false;
                    for (int k = vertices.Start[v]; k < vertices.Start[v + 1] && !also; k++)
                        also = template != null && vertices.Weight[k] > 0 && template[vertices.SourceVertex[k]];
                    if (also) continue;
                    count++;
                    push[v] = true;
                }
                Report.PassThroughTarget[e] = count;
                Report.PassThroughTemplate[e] = templateCount;
                if (count == 0) return;
                // Enforced: what the template keeps in front stays in front on the target.
                Report.PassThroughPushed[e] = onTarget.PushOut(result.Shapes[e], push, MeetingVertices(e));
                var pushedList = new List<int>();
                for (int v = 0; v < push.Length; v++) if (push[v]) pushedList.Add(v);
                var still = onTarget.Flags(result.Shapes[e], options.MovedTolerance * targetDiagonal, strict: true, pushedList);
                int left = 0;
                if (still != null) for (int v = 0; v < still.Length; v++) if (still[v] && push[v]) left++;
                Report.PassThroughLeft[e] = left;
            });
            for (int e = 0; e < shapes; e++)
            {
                if (Report.PassThroughLeft[e] < MinPassThroughToWarn) continue;
                string name = input.ShapeNames != null ? $"'{input.ShapeNames[e]}'" : $"{e}";
                result.Warnings.Add($"source shape {name}: {Report.PassThroughLeft[e]} target vertices still pass through another part's surface " +
                                    "where the template's do not, after being pushed back out (for example a closed lid through an eyeball " +
                                    "that sits much further forward than the template's)");
            }
            Report.CheckSeconds = clock.Elapsed.TotalSeconds;
        }

        /// <summary>The target vertices that shape e's closure can take through another part: those
        /// within twice the largest neutral gap it closes of a vertex it constrains (the lids around
        /// the eye in a blink, the lips in mouthClose). The check looks only there: a whole head's
        /// moving vertices, checked for every constrained shape, cost several times the transfer.
        /// Every piece's vertices there, not only the constrained pieces': closure does not change
        /// the others' solve, but what passes through there is as wrong (the ICT job's jawOpen: 17
        /// vertices of the mouth's inner pieces pushed back, up to 0.48 cm).</summary>
        List<int> AroundContacts(int e, Vec3[] target)
        {
            var near = new List<int>();
            double reach = 0;
            var constrained = new bool[target.Length];
            foreach (int r in _shapeRows[e])
            {
                reach = Math.Max(reach, 2 * _gap[r]);
                for (int j = _start[r]; j < _start[r + 1]; j++) constrained[_vertex[j]] = true;
            }
            if (!(reach > 0)) return near;
            var grid = new PointGrid(target, constrained, reach);
            // Only vertices in the constrained ones' box, grown by the reach, can be near one.
            var low = new Vec3(double.MaxValue, double.MaxValue, double.MaxValue);
            var high = -low;
            for (int v = 0; v < target.Length; v++)
                if (constrained[v]) { low = Vec3.Min(low, target[v]); high = Vec3.Max(high, target[v]); }
            low -= new Vec3(reach, reach, reach);
            high += new Vec3(reach, reach, reach);
            for (int v = 0; v < target.Length; v++)
            {
                var p = target[v];
                if (p.X < low.X || p.Y < low.Y || p.Z < low.Z || p.X > high.X || p.Y > high.Y || p.Z > high.Z) continue;
                if (grid.AnyWithin(p, reach)) near.Add(v);
            }
            return near;
        }

        /// <summary>For each of shape e's contact rows, the target vertex that carries most of each
        /// side's point: the pairs of vertices closure made meet.</summary>
        List<(int a, int b)> MeetingVertices(int e)
        {
            var pairs = new List<(int, int)>();
            foreach (int r in _shapeRows[e])
            {
                int a = -1, b = -1;
                double wa = 0, wb = 0;
                for (int j = _start[r]; j < _start[r + 1]; j++)
                {
                    double c = _coefficient[j];
                    if (c > wa) { wa = c; a = _vertex[j]; }
                    if (-c > wb) { wb = -c; b = _vertex[j]; }
                }
                if (a >= 0 && b >= 0) pairs.Add((a, b));
            }
            return pairs;
        }

        /// <summary>Fewer vertices than this passing through is not warned about: where the closest
        /// point on another part jumps between two triangles of a fold, round-off in the solve can
        /// flip the side of a vertex or two (the ICT head onto itself: 1 vertex of eyeBlink_R).</summary>
        public const int MinPassThroughToWarn = 5;
    }
}
