using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Deforms the source neutral onto the target neutral (Sumner &amp; Popović §5.1): minimise
    /// w_S E_S + w_I E_I + w_C E_C over the source vertices and each triangle's fourth vertex,
    /// markers held at their target positions. E_S = Σ ‖T_i − T_j‖² over edge-adjacent triangles,
    /// E_I = Σ ‖T_i − I‖², E_C = Σ ‖v_i − c_i‖² with c_i the closest compatible point on the target
    /// surface. A first round without E_C, then rounds with w_C rising. Only the triangles in
    /// <c>use</c> are fitted (the pieces that have markers); the other vertices stay where the
    /// alignment puts them. A closest point that another part of the source is much nearer to is
    /// not used (<see cref="MutualClosest"/>).
    /// </summary>
    public static class CorrespondenceSolver
    {
        public sealed class Result
        {
            public Vec3[] Deformed { get; set; }
            public SimilarityTransform Alignment { get; set; }
            public List<CorrespondenceRound> Rounds { get; } = new List<CorrespondenceRound>();
            /// <summary>Before the rounds: alignment, the constant terms, the symbolic analysis, the target's tree.</summary>
            public double SetupSeconds { get; set; }
            /// <summary>The target's tree the fit searched: the one passed in, else one over all its triangles.</summary>
            public TriangleTree TargetTree { get; set; }
        }

        public static Result Deform(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                    MarkerSet markers, CorrespondenceOptions options = null,
                                    Action<CorrespondenceRound> progress = null, CancellationToken cancel = default,
                                    bool[] use = null, TriangleTree targetTree = null)
        {
            options ??= new CorrespondenceOptions();
            var setupClock = Stopwatch.StartNew();
            var result = new Result();
            double targetDiagonal = Bounds.Diagonal(target);
            double sourceDiagonal = Bounds.Diagonal(source);

            // The similarity alignment from the markers: the meshes may differ in place, orientation and unit.
            var align = options.Align
                ? SimilarityTransform.Fit(markers.Pairs.Select(p => source[p.Source]).ToList(), markers.Pairs.Select(p => target[p.Target]).ToList())
                : SimilarityTransform.Identity;
            result.Alignment = align;
            var aligned = align.Apply(source);

            // Unknowns: vertices (those in a usable triangle) then one fourth vertex per usable triangle.
            int n = source.Length, m = sourceTriangles.Length / 3;
            var frames = new SourceFrames(aligned, sourceTriangles, align.Scale * sourceDiagonal);
            var valid = new bool[m];
            for (int t = 0; t < m; t++) valid[t] = frames.Valid[t] && (use == null || use[t]);
            var inTriangle = new bool[n];
            for (int t = 0; t < m; t++)
                if (valid[t]) for (int k = 0; k < 3; k++) inTriangle[sourceTriangles[3 * t + k]] = true;
            var fourth = new int[m];
            int unknowns = n;
            for (int t = 0; t < m; t++) fourth[t] = valid[t] ? unknowns++ : -1;
            var fixedValue = new Vec3[unknowns];
            var isFixed = new bool[unknowns];
            for (int v = 0; v < n; v++)
                if (!inTriangle[v]) { isFixed[v] = true; fixedValue[v] = aligned[v]; } // untouched or left out: where aligned
            bool anyHeld = false;
            var held = markers.Pairs.Where(options.Holds).Concat(options.AlsoHeld?.Pairs ?? Enumerable.Empty<MarkerPair>());
            foreach (var p in held) { isFixed[p.Source] = true; fixedValue[p.Source] = target[p.Target]; anyHeld = true; }
            var column = new int[unknowns];
            int size = 0;
            for (int u = 0; u < unknowns; u++) column[u] = isFixed[u] ? -1 : size++;

            // The constant part: smoothness and identity, and the ordering, once for every round.
            var neighbours = MeshAdjacency.EdgeNeighbours(sourceTriangles, valid);
            var coefficients = new Vec3[4 * m];
            for (int t = 0; t < m; t++)
                if (valid[t]) Array.Copy(frames.OperatorRows(t), 0, coefficients, 4 * t, 4);
            var terms = new CorrespondenceTerms(sourceTriangles, valid, fourth, coefficients, neighbours, column, size, fixedValue, options);
            var a0 = terms.Matrix;
            var diagonal = terms.Diagonal;
            // The rounds change only diagonal values: one ordering and symbolic analysis for all.
            // (AMD is sequential: the target's side of the setup meanwhile on the other core.)
            var parallel = new ParallelOptions { CancellationToken = cancel, MaxDegreeOfParallelism = Environment.ProcessorCount };
            CholeskySymbolic symbolic = null;
            PieceMatching pieces = null;
            double edge = 0;
            var tree = targetTree;
            Parallel.Invoke(parallel,
                () => symbolic = new CholeskySymbolic(a0),
                () =>
                {
                    edge = MeanEdgeLength(target, targetTriangles);
                    tree ??= new TriangleTree(target, targetTriangles); // a caller that has one passes it: building it is a large part of a small fit
                    pieces = new PieceMatching(n, sourceTriangles, target.Length, targetTriangles, markers);
                });
            targetTree = tree;
            result.TargetTree = tree;
            var block = new double[3 * size];
            var deformed = (Vec3[])aligned.Clone();
            for (int v = 0; v < n; v++) if (isFixed[v]) deformed[v] = fixedValue[v];
            result.SetupSeconds = setupClock.Elapsed.TotalSeconds;
            var x = new Vec3[unknowns]; // each round's solution: vertices, then fourth vertices

            // The first round has no closest points. With no marker held, its minimiser is the aligned
            // source itself (every gradient the identity, every vertex at rest: each energy zero), which
            // `deformed` already is, so it is skipped: a whole factorisation and solve saved.
            var weights = (anyHeld ? new[] { 0.0 } : new double[0]).Concat(options.ClosestPointWeights).ToArray();
            double maxDistance = options.MaxDistance * targetDiagonal;
            // Each vertex's closest target triangle in the last round that had closest points: a
            // bound for its search in the next (WarmBound).
            TriangleTree builtSourceTree = null, refittedSourceTree = null;
            var previousTriangle = new int[n];
            for (int v = 0; v < n; v++) previousTriangle[v] = -1;
            CholeskyFactor lastFactor = null; // its arrays serve the next round's
            CSparse.Storage.CompressedColumnStorage<double> a = null;
            foreach (var wc in weights)
            {
                cancel.ThrowIfCancellationRequested();
                var clock = Stopwatch.StartNew();
                double w = wc / (edge * edge);
                // The constant part again, in the last round's copy (a new one each round was 12 MB on the ICT head).
                if (a == null) a = a0.Clone(true);
                else Array.Copy(a0.Values, a.Values, a0.Values.Length);
                var rx = (double[])terms.Rx.Clone();
                var ry = (double[])terms.Ry.Clone();
                var rz = (double[])terms.Rz.Clone();
                var closest = new Vec3[n];
                var hasClosest = new bool[n];
                int count = 0;
                if (wc > 0)
                {
                    var normals = MeshAdjacency.VertexNormals(deformed, sourceTriangles);
                    // The source's own tree, for MutualClosest: built in the first such round, and
                    // after that the same nodes with their boxes refitted to the moved vertices (a
                    // pass over the triangles, no sorting). That test asks only whether some
                    // triangle lies within its bound, which a refitted tree answers as a new one.
                    TriangleTree sourceTree;
                    if (builtSourceTree == null) sourceTree = builtSourceTree = new TriangleTree(deformed, sourceTriangles, valid);
                    else sourceTree = refittedSourceTree = builtSourceTree.Refit(deformed, Everywhere.Low, Everywhere.High, 0, refittedSourceTree);
                    double tolerance = MutualClosest.Tolerance * edge;
                    // The queries in parallel (each writes only its own vertex), the sums in vertex order.
                    Parallel.For(0, n, parallel, v =>
                    {
                        if (column[v] < 0) return;
                        var allowed = pieces.TargetsForSourceVertex(v);
                        double bound = WarmBound(previousTriangle[v], deformed[v], normals[v], maxDistance, targetTree,
                                                 pieces.TargetTrianglePiece, allowed);
                        var hit = targetTree.Closest(deformed[v], normals[v], bound, pieces.TargetTrianglePiece, allowed);
                        previousTriangle[v] = hit.Triangle;
                        if (!hit.Found) return;
                        if (MutualClosest.AnotherPartIsNearer(sourceTree, hit.Point, targetTree.Normal(hit.Triangle), hit.Distance, tolerance,
                                                              pieces.SourceTrianglePiece, pieces.SourcePiecesOfTarget[pieces.TargetTrianglePiece[hit.Triangle]])) return;
                        closest[v] = hit.Point;
                        hasClosest[v] = true;
                    });
                    for (int v = 0; v < n; v++)
                    {
                        if (!hasClosest[v]) continue;
                        count++;
                        int c = column[v];
                        a.Values[diagonal[c]] += w;
                        rx[c] += w * closest[v].X;
                        ry[c] += w * closest[v].Y;
                        rz[c] += w * closest[v].Z;
                    }
                }
                // The rest term adds to the diagonal only: the analysed pattern still holds.
                if (options.RestWeight > 0) AddRest(a, diagonal, rx, ry, rz, column, aligned, options.RestWeight / (edge * edge));
                double closestSeconds = clock.Elapsed.TotalSeconds;
                CholeskyFactor factor;
                var previous = lastFactor;
                lastFactor = null;
                // By supernodes: each round's factorisation was most of the round (about 3x faster on the
                // ICT head's fit, 37,205 unknowns, than the up-looking one on two cores). The fit need not
                // match another thread count's to the bit, as the transfer's outputs must.
                try { factor = lastFactor = new CholeskyFactor(symbolic, a, bySupernodes: true, replaces: previous); }
                catch (NotPositiveDefiniteException e)
                {
                    throw new InvalidOperationException("the correspondence system is singular: a piece of the source has no marker (" + e.Message + ")", e);
                }
                factor.Gather(rx, block, 0, 3);
                factor.Gather(ry, block, 1, 3);
                factor.Gather(rz, block, 2, 3);
                factor.SolveBlock(block, 3);
                factor.Scatter(block, 0, 3, rx);
                factor.Scatter(block, 1, 3, ry);
                factor.Scatter(block, 2, 3, rz);
                for (int u = 0; u < unknowns; u++)
                {
                    int c = column[u];
                    x[u] = c >= 0 ? new Vec3(rx[c], ry[c], rz[c]) : fixedValue[u];
                }
                for (int v = 0; v < n; v++) deformed[v] = x[v];

                double solvedSeconds = clock.Elapsed.TotalSeconds;
                var round = Measure(x, n, m, sourceTriangles, fourth, coefficients, neighbours, options, wc, w, closest, hasClosest, targetTree, targetDiagonal, inTriangle, parallel);
                round.ClosestPointCount = count;
                round.Seconds = clock.Elapsed.TotalSeconds;
                round.ClosestPointSeconds = closestSeconds;
                round.SolveSeconds = solvedSeconds - closestSeconds;
                result.Rounds.Add(round);
                progress?.Invoke(round);
            }
            result.Deformed = deformed;
            return result;
        }

        /// <summary>A refitted tree's query box: every query (none of its subtrees left out).</summary>
        static class Everywhere
        {
            public static readonly Vec3 High = new Vec3(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity);
            public static readonly Vec3 Low = -High;
        }

        /// <summary>
        /// A search radius for a vertex's closest compatible target point that finds the very point
        /// the full radius finds, from its closest triangle of the last round (<paramref name="before"/>;
        /// −1: none): the vertex moved a little, and that triangle, still facing its way and in an
        /// allowed piece, is a candidate at a distance d, so nothing farther than d can be the
        /// closest. The tree then opens fewer boxes. Its search visits the same nodes in the same
        /// order, less those at least as far as the best found so far, so the first triangle at the
        /// least distance, the one it returns, is found just as before (<see cref="TriangleTree.BoundAbove"/>).
        /// </summary>
        public static double WarmBound(int before, Vec3 query, Vec3 normal, double maxDistance,
                                TriangleTree targetTree, int[] trianglePiece, bool[] allowedPieces)
        {
            if (before < 0) return maxDistance;
            if (normal.LengthSquared > 0 && !(Vec3.Dot(targetTree.Normal(before), normal) > 0)) return maxDistance;
            if (allowedPieces != null && !allowedPieces[trianglePiece[before]]) return maxDistance;
            return Math.Min(TriangleTree.BoundAbove(targetTree.DistanceTo(before, query)), maxDistance);
        }

        /// <summary>w_R Σ ‖v_i − a_i‖² over the free vertices, a_i the aligned position (<see cref="CorrespondenceOptions.RestWeight"/>).</summary>
        static void AddRest(CSparse.Storage.CompressedColumnStorage<double> a, int[] diagonal, double[] rx, double[] ry, double[] rz, int[] column, Vec3[] aligned, double w)
        {
            for (int v = 0; v < aligned.Length; v++)
            {
                int c = column[v];
                if (c < 0) continue;
                a.Values[diagonal[c]] += w;
                rx[c] += w * aligned[v].X;
                ry[c] += w * aligned[v].Y;
                rz[c] += w * aligned[v].Z;
            }
        }

        internal static double MeanEdgeLength(Vec3[] p, int[] tri)
        {
            double sum = 0;
            int count = 0;
            for (int t = 0; t < tri.Length / 3; t++)
                for (int k = 0; k < 3; k++)
                {
                    double l = (p[tri[3 * t + k]] - p[tri[3 * t + (k + 1) % 3]]).Length;
                    if (l > 0) { sum += l; count++; }
                }
            return count > 0 ? sum / count : 1;
        }

        static CorrespondenceRound Measure(Vec3[] x, int n, int m, int[] tri, int[] fourth, Vec3[] coefficients,
                                           List<(int, int)> neighbours, CorrespondenceOptions o, double wc, double w,
                                           Vec3[] closest, bool[] hasClosest, TriangleTree targetTree, double diagonal, bool[] fitted,
                                           ParallelOptions parallel)
        {
            Mat3 Gradient(int t)
            {
                // T = Σₖ xₖ cₖᵀ over the triangle's three vertices and its fourth vertex.
                return Mat3.Outer(x[tri[3 * t]], coefficients[4 * t]) + Mat3.Outer(x[tri[3 * t + 1]], coefficients[4 * t + 1])
                     + Mat3.Outer(x[tri[3 * t + 2]], coefficients[4 * t + 2]) + Mat3.Outer(x[fourth[t]], coefficients[4 * t + 3]);
            }
            var gradients = new Mat3[m];
            double identity = 0, smooth = 0, close = 0;
            for (int t = 0; t < m; t++)
            {
                if (fourth[t] < 0) continue;
                gradients[t] = Gradient(t);
                identity += (gradients[t] - Mat3.Identity).FrobeniusSquared;
            }
            foreach (var (i, j) in neighbours) smooth += (gradients[i] - gradients[j]).FrobeniusSquared;
            // Distances to the target in parallel (each vertex its own), summed in vertex order.
            // A vertex's closest point of this round lies on the target, so its distance bounds
            // the search (the nearest point is the same, found with fewer boxes opened); the
            // margin covers rounding.
            var distance = new double[n];
            Parallel.For(0, n, parallel, v =>
            {
                distance[v] = -1;
                if (!fitted[v] || !o.MeasureDistances) return; // left out (or only in degenerate triangles): not fitted
                double bound = hasClosest[v] ? TriangleTree.BoundAbove((x[v] - closest[v]).Length) : double.PositiveInfinity;
                var hit = targetTree.Closest(x[v], Vec3.Zero, bound);
                if (hit.Found) distance[v] = hit.Distance;
            });
            double sum = 0, max = 0;
            int measured = 0;
            for (int v = 0; v < n; v++)
            {
                if (hasClosest[v]) close += (x[v] - closest[v]).LengthSquared;
                if (distance[v] < 0) continue;
                sum += distance[v];
                max = Math.Max(max, distance[v]);
                measured++;
            }
            return new CorrespondenceRound
            {
                ClosestPointWeight = wc,
                Smoothness = o.SmoothnessWeight * smooth,
                Identity = o.IdentityWeight * identity,
                ClosestPoint = w * close,
                MeanDistance = !o.MeasureDistances ? double.NaN : measured > 0 ? sum / measured / diagonal : 0,
                MaxDistance = !o.MeasureDistances ? double.NaN : max / diagonal,
            };
        }
    }
}
