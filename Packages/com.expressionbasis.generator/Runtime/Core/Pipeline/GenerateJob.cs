using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>
    /// The one job behind the command line, the Unity window and Unity's batch mode:
    /// check → read meshes → correspondence → gradients and solve → sinks.
    /// Every entry point fills a <see cref="GenerateRequest"/>; the checks (topology, vertex
    /// counts, non-finite results, output collisions) and the progress exist only here.
    /// </summary>
    public sealed class GenerateJob
    {
        /// <summary>Progress lines for a person (the command line's stderr, Unity's log).</summary>
        public TextWriter Log { get; set; } = TextWriter.Null;
        /// <summary>Every phase and its fraction done (called from worker threads), for a progress bar.</summary>
        public Action<string, double> Progress { get; set; }
        public CancellationToken Cancel { get; set; }

        public GenerateResult Run(GenerateRequest q)
        {
            var total = Stopwatch.StartNew();
            var clock = Stopwatch.StartNew();
            var r = new GenerateResult { Request = q };
            _allocated = q.Transfer.AllocatedBytes?.Invoke() ?? 0;
            CheckRequest(q);
            GuardOutputs(q);

            Read(q, r);
            Mark(r, "read", clock);

            Correspond(q, r);
            DescribePieces(q, r);
            Mark(r, "correspondence", clock);

            Transfer(q, r);
            clock.Restart();
            _allocated = q.Transfer.AllocatedBytes?.Invoke() ?? 0;
            Cancel.ThrowIfCancellationRequested();

            // Past this point the run is not cancelled by the token: each output is written whole.
            Report("writing", 0);
            // Temporaries a killed run of ours left beside these outputs (never other files).
            int stale = AtomicFile.RemoveStaleTemporaries(q.Sinks.SelectMany(s => s.Files));
            if (stale > 0) Log.WriteLine($"  removed {stale} temporary file{(stale == 1 ? "" : "s")} an interrupted run left behind");
            var records = q.Sinks.OfType<IRunRecordSink>().ToList();
            foreach (var sink in q.Sinks.Where(s => !(s is IRunRecordSink))) Write(sink, r);
            Mark(r, "write", clock, cancellable: false);
            r.Timings.Add(new KeyValuePair<string, double>("total", total.Elapsed.TotalSeconds));
            foreach (var sink in records) Write(sink, r);
            Report("done", 1);
            return r;
        }

        // ---- check ----------------------------------------------------------------------------

        static void CheckRequest(GenerateRequest q)
        {
            if (q.SourceNeutralFile == null) throw new UsageException("--source-neutral is required");
            if (q.TargetObjFile == null && q.TargetMesh == null) throw new UsageException("--target-neutral is required");
            if (q.ShapeFiles.Count == 0) throw new UsageException("--source-shapes gives no expression besides the neutral meshes");
            if (q.ShapeNames.Count != q.ShapeFiles.Count) throw new ArgumentException("one name per shape file", nameof(q));
            if (q.MapFile != null && (q.MarkersFile != null || q.Markers != null)) throw new UsageException("give --markers or --map, not both");
            foreach (var f in new[] { q.SourceNeutralFile, q.TargetObjFile, q.MarkersFile, q.MapFile }.Concat(q.ShapeFiles))
            {
                if (f == null) continue;
                if (Directory.Exists(f)) throw new UsageException($"{f} is a folder, not a file");
                if (!File.Exists(f)) throw new UsageException($"{f}: no such file");
            }
            if (!(q.Transfer.PinTolerance >= 0 && q.Transfer.PinTolerance < 1)) throw new UsageException("--pin-tolerance must be in [0, 1)");
            var duplicate = q.ShapeNames.GroupBy(n => n, StringComparer.OrdinalIgnoreCase).FirstOrDefault(g => g.Count() > 1);
            if (duplicate != null)
                throw new UsageException($"two source shapes are named '{duplicate.Key}' (outputs and blendshapes are named by the file's stem): " +
                                         string.Join(", ", q.ShapeFiles.Where((p, i) => string.Equals(q.ShapeNames[i], duplicate.Key, StringComparison.OrdinalIgnoreCase))));
        }

        /// <summary>Before any work: no two outputs are one file, no output overwrites an input,
        /// every output's folder can be made and written.</summary>
        static void GuardOutputs(GenerateRequest q)
        {
            var inputs = new List<string> { q.SourceNeutralFile };
            if (q.TargetObjFile != null) inputs.Add(q.TargetObjFile);
            inputs.AddRange(q.ShapeFiles);
            if (q.MarkersFile != null) inputs.Add(q.MarkersFile);
            if (q.MapFile != null) inputs.Add(q.MapFile);
            var outputs = new List<KeyValuePair<string, string>>();
            foreach (var sink in q.Sinks)
                foreach (var f in sink.Files) outputs.Add(new KeyValuePair<string, string>(sink.Name, f));
            OutputGuard.CheckCollisions(outputs, message => new UsageException(message));
            OutputGuard.Check(null, outputs.Select(o => o.Value), inputs, message => new UsageException(message));
        }

        // ---- read meshes ----------------------------------------------------------------------

        /// <summary>Reads every mesh, on all cores (files parse independently).</summary>
        void Read(GenerateRequest q, GenerateResult r)
        {
            Log.WriteLine($"reading {q.ShapeFiles.Count + (q.TargetObjFile != null ? 2 : 1)} OBJ files");
            Report("reading", 0);
            var shapes = new Vec3[q.ShapeFiles.Count][];
            ObjMesh source = null, target = null;
            int read = 0;
            // One loop over every file, bounded (--threads, else the cores), so that at most that
            // many files are in memory as bytes at once; they share the buffers. The target, read
            // with its layout by the slower text path, goes first.
            var parallel = new ParallelOptions { CancellationToken = Cancel, MaxDegreeOfParallelism = q.Transfer.DegreeOfParallelism };
            var buffers = new ReadBuffers();
            int first = q.TargetObjFile != null ? 0 : 1;
            try
            {
                System.Threading.Tasks.Parallel.For(first, q.ShapeFiles.Count + 2, parallel, k =>
                {
                    if (k == 0) { target = ObjReader.ReadFile(q.TargetObjFile, keepLayout: true, buffers); return; }
                    if (k == 1) { source = ObjReader.ReadFile(q.SourceNeutralFile, keepLayout: false, buffers); return; }
                    int i = k - 2;
                    shapes[i] = ObjReader.ReadPositions(q.ShapeFiles[i], buffers);
                    int n = Interlocked.Increment(ref read);
                    if (n % 16 == 0) Log.WriteLine($"  read {n}/{q.ShapeFiles.Count} expressions");
                    Report("reading", (double)n / q.ShapeFiles.Count);
                });
            }
            catch (AggregateException e)
            {
                // The first file that failed, with its own message (file and line), not a wrapper.
                System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(e.Flatten().InnerExceptions[0]).Throw();
            }
            for (int i = 0; i < shapes.Length; i++)
                SourceShapeCheck.VertexCount(q.ShapeFiles[i], shapes[i].Length, q.SourceNeutralFile, source.VertexCount);
            r.SourceNeutral = source;
            r.SourceShapes = shapes;
            if (target != null)
            {
                r.Target = target;
                r.TargetIsFile = true;
                r.TargetPositions = target.Positions;
                r.TargetTriangles = target.Triangles;
            }
            else
            {
                r.TargetPositions = q.TargetMesh.Positions;
                r.TargetTriangles = q.TargetMesh.Triangles;
            }
        }

        // ---- correspondence -------------------------------------------------------------------

        /// <summary>Same topology: nothing to do (vertex i is vertex i). Otherwise the saved map, or
        /// the correspondence from the markers (through the cache when there is one).</summary>
        void Correspond(GenerateRequest q, GenerateResult r)
        {
            var source = r.SourceNeutral;
            if (q.MapFile != null)
            {
                r.Correspondence = MapFile.Read(q.MapFile, MeshFingerprint.Of(source.VertexCount, source.Triangles),
                                                MeshFingerprint.Of(r.TargetPositions.Length, r.TargetTriangles));
                r.CorrespondenceNote = $"Correspondence loaded from {q.MapFile}.";
                return;
            }
            bool hasMarkers = q.Markers != null || q.MarkersFile != null;
            bool sameTopology = r.TargetPositions.Length == source.VertexCount && r.TargetTriangles.AsSpan().SequenceEqual(source.Triangles);
            if (sameTopology)
            {
                // Vertex i is vertex i: exact, and better than any fit the markers could give.
                if (hasMarkers) Log.WriteLine("  the meshes share their topology: the markers are not needed and not used");
                return;
            }
            if (!hasMarkers) throw new InputException(DifferentTopologyMessage(q, r));

            var markers = q.Markers ?? MarkerSet.Read(q.MarkersFile);
            // Before the cache and the deformation: markers that do not fit one similarity are refused (or warned about).
            r.MarkerCheck = CorrespondenceStep.CheckMarkers(source.Positions, source.Triangles, r.TargetPositions, r.TargetTriangles,
                                                            markers, q.MarkersLabel, q.AcceptMarkers, Log);
            r.Warnings.AddRange(r.MarkerCheck.Warnings);
            var options = CorrespondenceOptionsOf(q);
            Func<MeshCorrespondence> compute = () => CorrespondenceStep.Compute(source.Positions, source.Triangles, r.TargetPositions, r.TargetTriangles,
                                                                              markers, q.MarkersLabel, options, Log, Progress, Cancel);
            int n = markers.Pairs.Count;
            if (q.CorrespondenceCache == null)
            {
                r.Correspondence = compute();
                r.CorrespondenceNote = $"Correspondence computed from {n} markers (not cached).";
                return;
            }
            Report("correspondence: looking in the cache", 0);
            r.Correspondence = q.CorrespondenceCache.GetOrCompute(source.Positions, source.Triangles, r.TargetPositions, r.TargetTriangles,
                                                                  markers, options, compute, out var use);
            r.CacheUse = use;
            if (use.Reused)
            {
                r.CorrespondenceNote = $"Correspondence reused from the cache ({use.File}): it was computed before for these meshes and {n} markers.";
                Report("correspondence reused from the cache (same meshes and markers as before)", 1);
            }
            else if (use.StoreFailure == null)
            {
                r.CorrespondenceNote = $"Correspondence computed from {n} markers and cached ({use.File}): the next run with these meshes and markers reuses it.";
                Report("correspondence computed and cached", 1);
            }
            else
            {
                r.CorrespondenceNote = $"Correspondence computed from {n} markers; it could not be cached ({use.StoreFailure}).";
                Report("correspondence computed (not cached)", 1);
            }
            Log.WriteLine("  " + r.CorrespondenceNote);
        }

        /// <summary>Across topologies: which pieces M transfers and which it leaves out, in the log.</summary>
        void DescribePieces(GenerateRequest q, GenerateResult r)
        {
            if (r.Correspondence == null) return;
            r.Pieces = PieceSummary.Of(r.SourceNeutral, r.TargetPositions, r.TargetTriangles, r.TargetIsFile ? r.Target : null, r.Correspondence.Map);
            Log.WriteLine("  " + r.Pieces.SourceLine());
            Log.WriteLine("  " + r.Pieces.TargetLine(q.Transfer.UnmatchedPieces));
            if (q.MapFile == null)
                r.Warnings.AddRange(r.Pieces.SmallPiecesOnSkin(r.SourceNeutral, r.TargetTriangles, r.TargetPositions.Length,
                                                               q.Markers ?? (q.MarkersFile != null ? MarkerSet.Read(q.MarkersFile) : null)));
        }

        /// <summary>The correspondence options of a request: its own, aligned as the transfer is.</summary>
        public static CorrespondenceOptions CorrespondenceOptionsOf(GenerateRequest q)
        {
            var o = q.Correspondence ?? new CorrespondenceOptions();
            return new CorrespondenceOptions
            {
                SmoothnessWeight = o.SmoothnessWeight,
                IdentityWeight = o.IdentityWeight,
                ClosestPointWeights = o.ClosestPointWeights,
                MaxDistance = o.MaxDistance,
                RequireAllPieces = o.RequireAllPieces,
                CoverageRings = o.CoverageRings,
                Align = q.Transfer.Align,
            };
        }

        static string DifferentTopologyMessage(GenerateRequest q, GenerateResult r)
        {
            var source = r.SourceNeutral;
            int targetCount = r.TargetPositions.Length;
            string hint = q.TargetMesh?.TopologyHint;
            string why;
            if (targetCount != source.VertexCount)
                why = $"has {targetCount} vertices but the source neutral {q.SourceNeutralFile} has {source.VertexCount}";
            else if (r.TargetIsFile)
                why = $"has the source neutral's {targetCount} vertices but other faces (first difference at line {FirstDifferentFaceLine(r.Target, source)})";
            else
                why = $"has the source neutral's {targetCount} vertices but other triangles";
            return $"{q.TargetName}: {why}{(hint != null ? " (" + hint + ")" : "")}; correspondence markers are required for meshes of different topology " +
                   "(--markers M.json or --map map.json on the command line, a Correspondence Markers asset in the Unity window)";
        }

        static int FirstDifferentFaceLine(ObjMesh a, ObjMesh b)
        {
            int n = Math.Min(a.TriangleCount, b.TriangleCount);
            for (int t = 0; t < n; t++)
                for (int k = 0; k < 3; k++)
                    if (a.Triangles[3 * t + k] != b.Triangles[3 * t + k]) return a.FaceLine[a.TriangleFace[t]];
            return a.FaceLine[a.TriangleFace[Math.Max(0, Math.Min(n, a.TriangleCount - 1))]];
        }

        // ---- gradients and solve --------------------------------------------------------------

        void Transfer(GenerateRequest q, GenerateResult r)
        {
            var input = new TransferInput
            {
                SourceNeutral = r.SourceNeutral.Positions,
                SourceTriangles = r.SourceNeutral.Triangles,
                SourceShapes = r.SourceShapes,
                TargetNeutral = r.TargetPositions,
                TargetTriangles = r.TargetTriangles,
                ShapeNames = q.ShapeNames,
            }.Through(r.Correspondence);
            Log.WriteLine($"solving {r.SourceShapes.Length} expressions on {r.TargetPositions.Length} vertices, {r.TargetTriangles.Length / 3} triangles");
            int lastQuarter = 0;
            var gate = new object();
            // The report's figures only when a sink reads them (a tenth of the job otherwise thrown away).
            var options = q.Transfer.WithMeasure(q.Sinks.Any(s => s is IMeasuredSink));
            r.Transfer = DeformationTransfer.Run(input, options, (phase, f) =>
            {
                Report(phase, f);
                lock (gate)
                {
                    if (f == 0) { Log.WriteLine($"  {phase}"); lastQuarter = 0; return; }
                    int quarter = (int)(f * 4);
                    if (quarter <= lastQuarter) return;
                    lastQuarter = quarter;
                    Log.WriteLine($"  {phase} {25 * quarter}%");
                }
            }, Cancel);
            r.Timings.AddRange(r.Transfer.Timings);
            r.Allocations.AddRange(r.Transfer.Allocations);
            r.Warnings.AddRange(r.Transfer.Warnings);
            var a = r.Transfer.Alignment;
            var (degrees, axis) = a.AxisAngle();
            Log.WriteLine(FormattableString.Invariant(
                $"  alignment: scale {a.Scale:G6}, rotation {degrees:F2}° about ({axis.X:F3}, {axis.Y:F3}, {axis.Z:F3}), translation ({a.Translation.X:G4}, {a.Translation.Y:G4}, {a.Translation.Z:G4}); {r.Transfer.PinnedCount} vertices pinned, {r.Transfer.AnchorCount} anchors, {r.Transfer.FreeVertexCount} solved"));
            var t = r.Transfer;
            if (t.UncoveredCount > 0 || t.UnmatchedCount > 0)
                Log.WriteLine($"  held: {t.UncoveredCount} vertices beyond the template's reach (at the neutral, {t.IdentityTriangleCount} triangles blending into it), " +
                              $"{t.UnmatchedCount} in {t.UnmatchedPieceCount} pieces without a counterpart ({(t.FollowingPieceCount > 0 ? $"{t.FollowingPieceCount} following the nearest transferred surface" : "at the neutral")})");
            foreach (var shape in r.Transfer.Shapes)
                foreach (var p in shape)
                    if (!p.IsFinite) throw new InvalidOperationException("the solve produced a non-finite position; nothing was written");
        }

        // ---- sinks ----------------------------------------------------------------------------

        void Write(IResultSink sink, GenerateResult r)
        {
            sink.Write(r);
            r.WrittenFiles.AddRange(sink.Files);
        }

        long _allocated; // the allocation count at the last phase's end, where the request counts them

        void Mark(GenerateResult r, string phase, Stopwatch clock, bool cancellable = true)
        {
            r.Timings.Add(new KeyValuePair<string, double>(phase, clock.Elapsed.TotalSeconds));
            var counter = r.Request.Transfer.AllocatedBytes;
            if (counter != null)
            {
                long now = counter();
                r.Allocations.Add(new KeyValuePair<string, long>(phase, now - _allocated));
                _allocated = now;
            }
            clock.Restart();
            if (cancellable) Cancel.ThrowIfCancellationRequested();
        }

        void Report(string phase, double fraction) => Progress?.Invoke(phase, Math.Max(0, Math.Min(1, fraction)));
    }

    /// <summary>A sink that records the run itself (the JSON report): written after every other
    /// sink, so that its timings include writing and the total.</summary>
    public interface IRunRecordSink : IResultSink { }
}
