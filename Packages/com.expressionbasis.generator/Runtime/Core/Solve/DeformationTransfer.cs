using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Deformation transfer (algorithm.md §1–5): gives the target the source's expressions.
    /// Source gradients (eq. 1) are expressed in the target's frame, matched through M (eq. 6),
    /// and the target vertices solved by least squares (eq. 9/10) from one factorization of
    /// Gᵀ G for all expressions.
    /// </summary>
    public static class DeformationTransfer
    {
        /// <summary>Called with a phase name and a fraction in [0, 1].</summary>
        public delegate void Progress(string phase, double fraction);

        public static TransferResult Run(TransferInput input, TransferOptions options = null,
                                         Progress progress = null, CancellationToken cancel = default)
        {
            // Closure's contact search runs beside the setup on a worker of its own: if the
            // transfer fails before it joins the search, the worker stops at its next shape.
            var abandon = CancellationTokenSource.CreateLinkedTokenSource(cancel);
            try { return Run(input, options, progress, cancel, abandon.Token); }
            finally { abandon.Cancel(); abandon.Dispose(); }
        }

        static TransferResult Run(TransferInput input, TransferOptions options, Progress progress,
                                  CancellationToken cancel, CancellationToken searchCancel)
        {
            options ??= new TransferOptions();
            var result = new TransferResult();
            var clock = Stopwatch.StartNew();
            var allocated = options.AllocatedBytes;
            long allocatedBefore = allocated?.Invoke() ?? 0;
            void Phase(string name)
            {
                // A phase in several parts (the solve's two halves with closure between) adds up.
                double seconds = clock.Elapsed.TotalSeconds;
                int known = result.Timings.FindIndex(kv => kv.Key == name);
                if (known < 0) result.Timings.Add(new KeyValuePair<string, double>(name, seconds));
                else result.Timings[known] = new KeyValuePair<string, double>(name, result.Timings[known].Value + seconds);
                if (allocated != null)
                {
                    long now = allocated(), bytes = now - allocatedBefore;
                    allocatedBefore = now;
                    int seen = result.Allocations.FindIndex(kv => kv.Key == name);
                    if (seen < 0) result.Allocations.Add(new KeyValuePair<string, long>(name, bytes));
                    else result.Allocations[seen] = new KeyValuePair<string, long>(name, result.Allocations[seen].Value + bytes);
                }
                clock.Restart();
                cancel.ThrowIfCancellationRequested();
            }

            var target = input.TargetNeutral;
            var source = input.SourceNeutral;
            var shapes = input.SourceShapes;
            int nT = target.Length;
            bool sameTopology = input.Map == null;
            var map = input.Map ?? TriangleMap.Identity(input.TargetTriangles.Length / 3);
            var vertices = input.Vertices ?? VertexCorrespondence.Identity(nT);
            for (int e = 0; e < shapes.Count; e++)
                if (shapes[e].Length != source.Length)
                    throw new ArgumentException($"expression {e} has {shapes[e].Length} vertices; the source neutral has {source.Length}");
            if (input.ShapeNames != null && input.ShapeNames.Count != shapes.Count)
                throw new ArgumentException($"{input.ShapeNames.Count} shape names for {shapes.Count} source shapes");
            if (sameTopology && (source.Length != nT || input.SourceTriangles.Length != input.TargetTriangles.Length))
                throw new ArgumentException($"same-topology transfer needs equal meshes: the source has {source.Length} vertices and {input.SourceTriangles.Length / 3} triangles, the target {nT} and {input.TargetTriangles.Length / 3}");
            double targetDiagonal = Bounds.Diagonal(target);
            double sourceDiagonal = Bounds.Diagonal(source);

            // Alignment: the similarity from the source neutral onto the target neutral.
            progress?.Invoke("align", 0);
            var align = input.Alignment ?? (options.Align && sameTopology
                ? SimilarityTransform.Fit(source, target)
                : SimilarityTransform.Identity);
            result.Alignment = align;
            var alignedSource = align.Apply(source);
            Phase("align");

            // Closure's contact search reads the template alone: it starts now, beside the setup below.
            var contactSearch = options.Closure != null
                ? new OverlappedContactSearch(input, options.Closure, sourceDiagonal, options.DegreeOfParallelism, searchCancel)
                : null;

            // Equations (2)–(5) on the target, equation (1)'s V⁻¹ on the source.
            progress?.Invoke("gradient operator", 0);
            var op = new TargetGradientOperator(target, input.TargetTriangles, targetDiagonal);
            var frames = new SourceFrames(source, input.SourceTriangles, sourceDiagonal);
            result.DegenerateTargetTriangles = op.DegenerateCount;
            result.DegenerateSourceTriangles = frames.DegenerateCount;
            // Each pair's weight in the sum (area, so that thin triangles count for little); 0 leaves it out.
            var weight = PairWeights.Compute(map, op.Valid, frames.Valid, target, input.TargetTriangles, alignedSource, input.SourceTriangles);
            // How far M reaches: the identity where it does not, held vertices beyond, pieces without a counterpart.
            var coverage = TargetCoverage.Of(map, target, input.TargetTriangles, op.Valid, options.HoldDistance * targetDiagonal);
            var usedTriangle = new bool[op.Valid.Length];
            for (int p = 0; p < map.Count; p++)
                if (weight[p] > 0) usedTriangle[map.Target[p]] = true;
            for (int t = 0; t < usedTriangle.Length; t++)
                if (coverage.IdentityWeight[t] > 0) usedTriangle[t] = true;

            // Which target vertices are held: still ones (pinning), those beyond M's reach or in
            // pieces without a counterpart, and one anchor per piece.
            double pinTolerance = options.PinTolerance * sourceDiagonal;
            var still = options.Pin ? StillVertices(vertices, MovedVertices(source, shapes, pinTolerance)) : null;
            var fixedVertices = FixedVertices.Plan(target, input.TargetTriangles, usedTriangle, still, coverage.Held, coverage.Covered);
            var follow = options.UnmatchedPieces == UnmatchedPieceMotion.Follow
                ? new RigidFollow(target, input.TargetTriangles, op.Valid, coverage) : null;
            if (options.Pin) WarnAboutShapesThatMoveEverything(result, input, pinTolerance, vertices, fixedVertices);
            var localDeformation = LocalDeformations(fixedVertices, input.TargetTriangles, alignedSource,
                                                     input.DeformedSource ?? target, input.SourceTriangles, map, weight);
            result.PinnedCount = fixedVertices.PinnedCount;
            result.AnchorCount = fixedVertices.AnchorCount;
            result.IsolatedCount = fixedVertices.IsolatedCount;
            result.ComponentCount = fixedVertices.ComponentCount;
            result.UncoveredCount = fixedVertices.UncoveredCount;
            result.UnmatchedCount = fixedVertices.UnmatchedCount;
            result.UnmatchedPieceCount = coverage.UnmatchedPieces.Count;
            result.FollowingPieceCount = follow?.PieceCount ?? 0;
            result.IdentityTriangleCount = coverage.IdentityTriangleCount;

            var normal = new NormalEquations(op, map, weight, fixedVertices, coverage.IdentityWeight);
            result.FreeVertexCount = normal.FreeCount;
            Phase("gradient operator");

            // ---- Closure (issue 8; Closure.cs): contact pairs of the source met on the target, as
            // equality constraints on the same factorization. Off when options.Closure is null.
            // Planned here, where the search that began beside the setup is joined, before the
            // factorization's and the gradients' parallel loops need every allowed thread.
            Closure closure = null;
            if (contactSearch != null)
            {
                progress?.Invoke("closure", 0);
                closure = Closure.Plan(input, contactSearch, align, usedTriangle);
                result.Closure = closure.Report;
                Phase("closure");
            }

            progress?.Invoke("factorization", 0);
            var system = new FactoredSystem(normal.Matrix, options.Threads);
            result.FactorNonZeros = system.FactorNonZeros;
            Phase("factorization");

            // Right-hand sides: every expression × 3 coordinates, and the fixed vertices' positions.
            progress?.Invoke("source gradients", 0);
            int shapeCount = shapes.Count;
            var fixedPositions = new Vec3[shapeCount][];
            var columns = new double[3 * shapeCount][];
            int done = 0;
            var parallel = new ParallelOptions { CancellationToken = cancel, MaxDegreeOfParallelism = options.DegreeOfParallelism };
            // Each running body's gradients buffer, reused for the next shape: as many as run at once.
            var gradientBuffers = new WorkerBuffers<Mat3>(frames.InverseNeutralFrame.Length);
            // The source triangles M reads (all of them for the same topology).
            bool[] neededSource = null;
            if (!sameTopology)
            {
                neededSource = new bool[frames.InverseNeutralFrame.Length];
                for (int p = 0; p < map.Count; p++) neededSource[map.Source[p]] = true;
            }
            Parallel.For(0, shapeCount, parallel, e =>
            {
                var gradients = sameTopology ? null : gradientBuffers.Rent(); // same topology: each made as it is used
                var shape = shapes[e];
                var x = FixedPositions(target, source, shape, fixedVertices, localDeformation, vertices, align);
                fixedPositions[e] = x;
                var rx = new double[normal.FreeCount];
                var ry = new double[normal.FreeCount];
                var rz = new double[normal.FreeCount];
                if (sameTopology)
                    normal.AccumulateRightHandSide(op, map, weight, frames, shape, align.Rotation, x, rx, ry, rz);
                else
                {
                    frames.AlignedGradients(shape, align.Rotation, gradients, neededSource);
                    normal.AccumulateRightHandSide(op, map, weight, gradients, x, rx, ry, rz);
                }
                columns[3 * e] = rx;
                columns[3 * e + 1] = ry;
                columns[3 * e + 2] = rz;
                if (gradients != null) gradientBuffers.Return(gradients);
                progress?.Invoke("source gradients", Interlocked.Increment(ref done) / (double)shapeCount);
            });
            Phase("source gradients");

            if (options.KeepLinearSystem)
                result.LinearSystem = new LinearSystem { Matrix = normal.Matrix?.Clone(true), RightHandSides = Array.ConvertAll(columns, c => (double[])c.Clone()) };

            // ---- Closure (issue 8; Closure.cs): the constraints planned above, applied between the
            // two halves of the solve.

            progress?.Invoke("solve", 0);
            if (closure == null) system.SolveInPlace(columns, options.Threads);
            else
            {
                system.ForwardInPlace(columns, options.Threads);
                Phase("solve");
                closure.Apply(system, normal, columns, fixedPositions, parallel);
                Phase("closure");
                system.BackwardInPlace(columns, options.Threads);
            }
            Phase("solve");
            // ---- end closure

            // Assemble the outputs and measure them.
            result.Shapes = new Vec3[shapeCount][];
            Parallel.For(0, shapeCount, parallel, e =>
            {
                var x = fixedPositions[e];
                for (int v = 0; v < nT; v++)
                {
                    int c = normal.Column[v];
                    if (c >= 0) x[v] = new Vec3(columns[3 * e][c], columns[3 * e + 1][c], columns[3 * e + 2][c]);
                }
                result.Shapes[e] = x;
            });
            Phase("assemble");

            // ---- locality (issue 8): each shape moves only where the template's moves (Locality.cs) ----
            if (options.Locality)
            {
                progress?.Invoke("locality", 0);
                // Every held vertex stays as the solve left it: pinned ones, those beyond the
                // template's reach and pieces without a counterpart (which follow below, or stay).
                var pinned = new bool[nT];
                for (int v = 0; v < nT; v++)
                {
                    var kind = fixedVertices.Kind[v];
                    pinned[v] = kind == FixedKind.Pinned || kind == FixedKind.Uncovered || kind == FixedKind.Unmatched;
                }
                var locality = new Locality(target, input.TargetTriangles, source, shapes, vertices, align,
                                            fixedVertices.Piece, fixedVertices.ComponentCount, pinned,
                                            alignedSource, input.DeformedSource ?? target, input.SourceTriangles, map, weight,
                                            options.LocalityStill, options.LocalityFull);
                Parallel.For(0, shapeCount, parallel, locality.NewScratch, (e, _, scratch) =>
                {
                    locality.Apply(result.Shapes[e], e, scratch);
                    return scratch;
                }, _ => { });
                Phase("locality");
            }
            // ---- end locality ----

            // Pieces without a counterpart follow the surface nearest to them, as it finally moves.
            if (follow != null) Parallel.For(0, shapeCount, parallel, e => follow.Apply(target, result.Shapes[e]));

            // ---- Closure's check: parts that pass through others where the template's do not are pushed
            // back out (Closure.cs), before the measuring, which sees the final shapes.
            if (closure != null)
            {
                closure.CheckPassThrough(result, input, fixedVertices, vertices, frames.Valid, options.Closure, sourceDiagonal, targetDiagonal, parallel);
                Phase("closure check");
            }
            // ---- end closure

            if (options.Measure)
            {
                result.Statistics = new ShapeStatistics[shapeCount];
                // P_t = W W⁺ of each used target triangle, the same for every shape.
                var projection = new Mat3[op.Valid.Length];
                for (int p = 0; p < map.Count; p++)
                    if (weight[p] > 0) projection[map.Target[p]] = op.Apply(map.Target[p], target);
                Parallel.For(0, shapeCount, parallel, e =>
                {
                    var gradients = gradientBuffers.Rent();
                    frames.AlignedGradients(shapes[e], align.Rotation, gradients, neededSource);
                    result.Statistics[e] = Measure(result.Shapes[e], target, op, map, weight, gradients, projection);
                    gradientBuffers.Return(gradients);
                });
                Phase("measure");
            }
            return result;
        }

        /// <summary>Target vertices every source vertex of whose sample is still: they are pinned.</summary>
        static bool[] StillVertices(VertexCorrespondence vertices, bool[] sourceMoved)
        {
            var still = new bool[vertices.TargetVertexCount];
            for (int v = 0; v < still.Length; v++)
            {
                bool s = vertices.Start[v + 1] > vertices.Start[v];
                for (int e = vertices.Start[v]; e < vertices.Start[v + 1] && s; e++)
                    if (vertices.Weight[e] > 0 && sourceMoved[vertices.SourceVertex[e]]) s = false;
                still[v] = s;
            }
            return still;
        }

        /// <summary>One expression's positions of the fixed vertices (every other entry is the
        /// target neutral and is overwritten by the solve): pinned ones stay; anchors and isolated
        /// ones move by F × the aligned source displacement sampled there.</summary>
        static Vec3[] FixedPositions(Vec3[] target, Vec3[] source, Vec3[] shape, FixedVertices fixedVertices, Mat3[] localDeformation,
                                     VertexCorrespondence vertices, SimilarityTransform align)
        {
            var x = (Vec3[])target.Clone();
            for (int i = 0; i < fixedVertices.Moving.Length; i++)
            {
                int v = fixedVertices.Moving[i];
                var d = align.ApplyToVector(vertices.Sample(v, s => shape[s] - source[s]));
                x[v] = target[v] + localDeformation[i] * d;
            }
            return x;
        }

        /// <summary>A source shape that moves more than this share of the source's vertices is
        /// named in a warning: pinning holds only the vertices that no shape moves.</summary>
        public const double WholeMeshShare = 0.9;

        /// <summary>
        /// Pinning holds the vertices that no source shape moves, so one shape that moves the whole
        /// head (an identity taken from a folder with the expressions) silently leaves nothing
        /// pinned, and the other shapes drift as pinning was there to prevent. Each shape that
        /// moves more than <see cref="WholeMeshShare"/> of the source's vertices gets a warning
        /// that names it and says how many vertices pinning holds with it and would hold without
        /// every such shape.
        /// </summary>
        static void WarnAboutShapesThatMoveEverything(TransferResult result, TransferInput input, double pinTolerance,
                                                      VertexCorrespondence vertices, FixedVertices fixedVertices)
        {
            var shapes = input.SourceShapes;
            var neutral = input.SourceNeutral;
            int n = neutral.Length;
            if (n == 0) return;
            var wholeMesh = new List<int>();
            var movedCount = new int[shapes.Count];
            for (int e = 0; e < shapes.Count; e++)
            {
                foreach (bool m in MovedVertices(neutral, new[] { shapes[e] }, pinTolerance)) if (m) movedCount[e]++;
                if (movedCount[e] > WholeMeshShare * n) wholeMesh.Add(e);
            }
            if (wholeMesh.Count == 0) return;
            var others = new List<Vec3[]>();
            for (int e = 0; e < shapes.Count; e++) if (!wholeMesh.Contains(e)) others.Add(shapes[e]);
            var stillWithout = StillVertices(vertices, MovedVertices(neutral, others, pinTolerance));
            int pinnedWithout = 0;
            for (int v = 0; v < stillWithout.Length; v++)
                if (stillWithout[v] && fixedVertices.Piece[v] >= 0) pinnedWithout++; // as Plan pins: vertices in a piece
            string without = wholeMesh.Count > 1 ? $"without the {wholeMesh.Count} such shapes" : "without it";
            foreach (int e in wholeMesh)
            {
                string name = input.ShapeNames != null ? $"'{input.ShapeNames[e]}'" : $"{e}";
                result.Warnings.Add(FormattableString.Invariant(
                    $"source shape {name} moves {movedCount[e]} of the {n} source vertices ({Math.Floor(100.0 * movedCount[e] / n)}%), ") +
                    FormattableString.Invariant(
                    $"so pinning holds only {fixedVertices.PinnedCount} still target vertices ({pinnedWithout} {without}) and the other shapes can drift; ") +
                    "leave whole-head shapes such as identities out of the source shapes");
            }
        }

        /// <summary>Source vertices that some expression moves by more than <paramref name="tolerance"/>.</summary>
        public static bool[] MovedVertices(Vec3[] neutral, IReadOnlyList<Vec3[]> shapes, double tolerance)
        {
            var moved = new bool[neutral.Length];
            double t2 = tolerance * tolerance;
            foreach (var shape in shapes)
                for (int v = 0; v < neutral.Length; v++)
                    if (!moved[v] && (shape[v] - neutral[v]).LengthSquared > t2) moved[v] = true;
            return moved;
        }

        /// <summary>
        /// For each anchor or isolated vertex, the deformation F from the aligned source neutral to
        /// the target, so that the vertex's displacement is F times the source's aligned
        /// displacement and a scaled target gets scaled motion. F is the piece's best affine fit
        /// (<see cref="PieceDeformation.PerPiece"/>; across topologies against the correspondence's
        /// fit, so that triangles of other sizes do not read as a scale).
        /// It was the mean of V′V⁻¹ over the anchor's own triangles, which let one thin triangle there
        /// (its V′V⁻¹ scales the normal by the square root of its area ratio) or the neighbours its
        /// apex distorts move the whole piece, by 20% of the largest displacement at a sine of
        /// 1e-2 with pinning off. The fit over the piece averages over all of its triangles, by
        /// area, and is exact where the target is a similarity of the source, as the mean was.
        /// Isolated vertices, in no piece, take the fit over every used pair (they took F = I, so
        /// without the alignment to scale it their motion missed the target's size).
        /// </summary>
        static Mat3[] LocalDeformations(FixedVertices fixedVertices, int[] targetTriangles, Vec3[] alignedSource, Vec3[] deformedSource,
                                        int[] sourceTriangles, TriangleMap map, double[] weight)
        {
            var moving = fixedVertices.Moving;
            var result = new Mat3[moving.Length];
            if (moving.Length == 0) return result;
            int pieces = fixedVertices.ComponentCount; // index `pieces`: every piece together
            var f = PieceDeformation.PerPiece(fixedVertices.Piece, pieces, targetTriangles, alignedSource, deformedSource,
                                              sourceTriangles, map, weight);
            for (int i = 0; i < moving.Length; i++)
            {
                int r = fixedVertices.Piece[moving[i]];
                result[i] = f[r < 0 ? pieces : r];
            }
            return result;
        }

        static ShapeStatistics Measure(Vec3[] x, Vec3[] target, TargetGradientOperator op, TriangleMap map, double[] weight,
                                       Mat3[] sourceGradient, Mat3[] targetProjection)
        {
            double max = 0, sum = 0;
            for (int v = 0; v < x.Length; v++)
            {
                double d = (x[v] - target[v]).Length;
                sum += d;
                if (d > max) max = d;
            }
            double residual = 0, change = 0;
            for (int p = 0; p < map.Count; p++)
            {
                double w = weight[p];
                if (!(w > 0)) continue;
                int t = map.Target[p];
                var projection = targetProjection[t]; // P_t = W W⁺: the target plane's projection
                var wanted = sourceGradient[map.Source[p]] * projection;
                residual += w * (op.Apply(t, x) - wanted).FrobeniusSquared;
                change += w * (wanted - projection).FrobeniusSquared;
            }
            return new ShapeStatistics
            {
                MaxDisplacement = max,
                MeanDisplacement = x.Length > 0 ? sum / x.Length : 0,
                GradientResidual = change > 0 ? Math.Sqrt(residual / change) : Math.Sqrt(residual),
            };
        }
    }
}
