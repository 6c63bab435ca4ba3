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
using ExpressionBasis.Output;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>The whole `generate` job: read meshes → correspondence → gradients → solve → write.</summary>
    public sealed class GenerateJob
    {
        public GenerateOptions Options { get; }
        public TextWriter Log { get; set; } = TextWriter.Null;
        public CancellationToken Cancel { get; set; }

        /// <summary>Wall-clock seconds of each phase of the last run.</summary>
        public List<KeyValuePair<string, double>> Timings { get; } = new List<KeyValuePair<string, double>>();
        public TransferResult Result { get; private set; }
        public List<string> ShapeNames { get; private set; }
        public List<string> WrittenFiles { get; } = new List<string>();
        public ObjMesh Target { get; private set; }
        /// <summary>The correspondence used (different topologies), computed or loaded.</summary>
        public MeshCorrespondence Correspondence { get; private set; }

        /// <summary>Reads the markers and computes the correspondence, logging each round.</summary>
        public static MeshCorrespondence ComputeCorrespondence(GenerateOptions o, ObjMesh source, ObjMesh target, TextWriter log, CancellationToken cancel)
        {
            var markers = MarkerSet.Read(o.MarkersPath);
            log.WriteLine($"correspondence from {markers.Pairs.Count} markers: deforming the source onto the target");
            return MeshCorrespondence.Compute(source.Positions, source.Triangles, target.Positions, target.Triangles, markers, o.MarkersPath,
                new CorrespondenceOptions { Align = o.Align }, round => log.WriteLine(
                    FormattableString.Invariant($"  round w_C={round.ClosestPointWeight,-6} energy {round.Energy:G4} (smooth {round.Smoothness:G3}, identity {round.Identity:G3}, closest {round.ClosestPoint:G3}); distance to target mean {round.MeanDistance:E2}, max {round.MaxDistance:E2} × diagonal; {round.Seconds:F2} s")),
                cancel);
        }

        public GenerateJob(GenerateOptions options) { Options = options; }

        public void Run()
        {
            var o = Options;
            var clock = Stopwatch.StartNew();
            var total = Stopwatch.StartNew();
            Check(o);
            var shapePaths = ShapePaths.Expand(o.SourceShapes)
                .Where(p => !AtomicFile.SamePath(p, o.SourceNeutral) && !AtomicFile.SamePath(p, o.TargetNeutral))
                .ToList();
            if (shapePaths.Count == 0) throw new UsageException("--source-shapes gives no expression besides the neutral meshes");
            var names = shapePaths.Select(ShapePaths.ShapeName).ToList();
            var duplicate = names.GroupBy(n => n, StringComparer.OrdinalIgnoreCase).FirstOrDefault(g => g.Count() > 1);
            if (duplicate != null)
                throw new UsageException($"two source shapes are named '{duplicate.Key}' (outputs are named by the file's stem): " +
                                         string.Join(", ", shapePaths.Where(p => string.Equals(ShapePaths.ShapeName(p), duplicate.Key, StringComparison.OrdinalIgnoreCase))));
            var outputs = names.Select(n => Path.Combine(o.OutputFolder, n + ".obj")).ToList();
            var inputs = new List<string> { o.SourceNeutral, o.TargetNeutral };
            inputs.AddRange(shapePaths);
            if (o.MarkersPath != null) inputs.Add(o.MarkersPath);
            if (o.MapPath != null) inputs.Add(o.MapPath);
            if (File.Exists(o.OutputFolder)) throw new UsageException($"--out {o.OutputFolder} is a file; it must be a folder (created if missing)");
            Directory.CreateDirectory(o.OutputFolder);
            OutputGuard.Check(o.OutputFolder, outputs.Concat(new[] { o.ReportPath, o.GltfPath, o.PreviewPath }.Where(p => p != null)), inputs,
                              message => new UsageException(message));
            ShapeNames = names;

            // Read meshes (both cores: files parse independently).
            Log.WriteLine($"reading {shapePaths.Count + 2} OBJ files");
            var shapes = new Vec3[shapePaths.Count][]; // positions only: the neutral's faces serve every shape
            ObjMesh sourceNeutral = null, target = null;
            int read = 0;
            var parallel = new ParallelOptions { CancellationToken = Cancel, MaxDegreeOfParallelism = o.Threads > 0 ? o.Threads : -1 };
            Parallel.Invoke(parallel,
                () => sourceNeutral = ObjMesh.Read(o.SourceNeutral, keepLayout: false),
                () => target = ObjMesh.Read(o.TargetNeutral, keepLayout: true),
                () => Parallel.For(0, shapePaths.Count, parallel, i =>
                {
                    shapes[i] = ObjMesh.Read(shapePaths[i], keepLayout: false).Positions;
                    int r = Interlocked.Increment(ref read);
                    if (r % 16 == 0) Log.WriteLine($"  read {r}/{shapePaths.Count} expressions");
                }));
            Target = target;
            for (int i = 0; i < shapes.Length; i++)
                SourceShapeCheck.VertexCount(shapePaths[i], shapes[i].Length, o.SourceNeutral, sourceNeutral.VertexCount);
            Mark("read", clock);

            var input = new TransferInput
            {
                SourceNeutral = sourceNeutral.Positions,
                SourceTriangles = sourceNeutral.Triangles,
                SourceShapes = shapes,
                TargetNeutral = target.Positions,
                TargetTriangles = target.Triangles,
            };
            if (o.MarkersPath != null || o.MapPath != null)
            {
                Correspondence = o.MapPath != null
                    ? MapFile.Read(o.MapPath, MeshFingerprint.Of(sourceNeutral.VertexCount, sourceNeutral.Triangles), MeshFingerprint.Of(target.VertexCount, target.Triangles))
                    : ComputeCorrespondence(o, sourceNeutral, target, Log, Cancel);
                input.Through(Correspondence);
            }
            else
            {
                if (target.VertexCount != sourceNeutral.VertexCount)
                    throw new InputException($"{o.TargetNeutral}: has {target.VertexCount} vertices but the source neutral {o.SourceNeutral} has {sourceNeutral.VertexCount}; meshes of different topology need a correspondence (--markers M.json or --map map.json)");
                if (!target.Triangles.AsSpan().SequenceEqual(sourceNeutral.Triangles))
                    throw new InputException($"{o.TargetNeutral}: has the source neutral's {target.VertexCount} vertices but other faces (first difference at line {FirstDifferentFaceLine(target, sourceNeutral)}); meshes of different topology need a correspondence (--markers M.json or --map map.json)");
            }
            Mark("correspondence", clock);

            Log.WriteLine($"solving {shapes.Length} expressions on {target.VertexCount} vertices, {target.TriangleCount} triangles");
            var options = new TransferOptions { Pin = o.Pin, PinTolerance = o.PinTolerance, Align = o.Align, Threads = o.Threads };
            int lastQuarter = 0;
            var gate = new object();
            Result = DeformationTransfer.Run(input, options, (phase, f) =>
            {
                lock (gate)
                {
                    if (f == 0) { Log.WriteLine($"  {phase}"); lastQuarter = 0; return; }
                    int quarter = (int)(f * 4);
                    if (quarter <= lastQuarter) return;
                    lastQuarter = quarter;
                    Log.WriteLine($"  {phase} {25 * quarter}%");
                }
            }, Cancel);
            Timings.AddRange(Result.Timings);
            var (degrees, axis) = Result.Alignment.AxisAngle();
            Log.WriteLine(FormattableString.Invariant(
                $"  alignment: scale {Result.Alignment.Scale:G6}, rotation {degrees:F2}° about ({axis.X:F3}, {axis.Y:F3}, {axis.Z:F3}), translation ({Result.Alignment.Translation.X:G4}, {Result.Alignment.Translation.Y:G4}, {Result.Alignment.Translation.Z:G4}); {Result.PinnedCount} vertices pinned, {Result.AnchorCount} anchors, {Result.FreeVertexCount} solved"));
            clock.Restart();
            foreach (var shape in Result.Shapes)
                foreach (var p in shape)
                    if (!p.IsFinite) throw new InvalidOperationException("the solve produced a non-finite position; nothing was written");

            // Write: each output whole (temporary file, then rename).
            Log.WriteLine($"writing {outputs.Count} OBJ files to {o.OutputFolder}");
            Parallel.For(0, outputs.Count, parallel, i =>
                AtomicFile.Write(outputs[i], w => MeshToString.Write(w, target, Result.Shapes[i])));
            WrittenFiles.AddRange(outputs);
            if (o.PreviewPath != null)
            {
                var rows = new List<ContactSheet.Row>
                {
                    new ContactSheet.Row { Label = "source", Triangles = sourceNeutral.Triangles, Colour = (150, 175, 205) },
                    new ContactSheet.Row
                    {
                        Label = "target", Triangles = target.Triangles, Colour = (215, 175, 150),
                        Forward = Result.Alignment.Rotation * new Vec3(0, 0, -1), Up = Result.Alignment.Rotation * new Vec3(0, 1, 0),
                    },
                };
                rows[0].Frames.Add(sourceNeutral.Positions);
                rows[0].Frames.AddRange(shapes);
                rows[1].Frames.Add(target.Positions);
                rows[1].Frames.AddRange(Result.Shapes);
                var png = ContactSheet.Render(rows);
                AtomicFile.WriteBytes(o.PreviewPath, png);
                WrittenFiles.Add(o.PreviewPath);
            }
            if (o.GltfPath != null)
            {
                AtomicFile.WriteAllText(o.GltfPath, GltfWriter.Write(target, Result.Shapes, names));
                WrittenFiles.Add(o.GltfPath);
            }
            Mark("write", clock);
            Timings.Add(new KeyValuePair<string, double>("total", total.Elapsed.TotalSeconds));

            if (o.ReportPath != null)
            {
                var inputNames = new Dictionary<string, string>
                {
                    ["sourceNeutral"] = o.SourceNeutral,
                    ["targetNeutral"] = o.TargetNeutral,
                    ["shapes"] = shapePaths.Count.ToString(System.Globalization.CultureInfo.InvariantCulture),
                    ["pin"] = o.Pin ? "on" : "off",
                    ["markers"] = o.MarkersPath,
                    ["map"] = o.MapPath,
                };
                var correspondence = Correspondence;
                AtomicFile.WriteAllText(o.ReportPath, TransferReport.ToJson(Result, names, Timings, inputNames, Bounds.Diagonal(target.Positions),
                    correspondence == null ? (Action<Json.JsonWriter>)null : w =>
                    {
                        w.Name("correspondence").BeginObject()
                         .Property("pairs", correspondence.Map.Count)
                         .Property("propagatedTriangles", correspondence.PropagatedTriangles)
                         .Name("rounds").BeginArray();
                        foreach (var round in correspondence.Rounds) MapFile.Round(w, round);
                        w.EndArray().EndObject();
                    }));
                WrittenFiles.Add(o.ReportPath);
            }
        }

        void Mark(string phase, Stopwatch clock)
        {
            Timings.Add(new KeyValuePair<string, double>(phase, clock.Elapsed.TotalSeconds));
            clock.Restart();
            Cancel.ThrowIfCancellationRequested();
        }

        static int FirstDifferentFaceLine(ObjMesh a, ObjMesh b)
        {
            int n = Math.Min(a.TriangleCount, b.TriangleCount);
            for (int t = 0; t < n; t++)
                for (int k = 0; k < 3; k++)
                    if (a.Triangles[3 * t + k] != b.Triangles[3 * t + k]) return a.FaceLine[a.TriangleFace[t]];
            return a.FaceLine[a.TriangleFace[Math.Max(0, Math.Min(n, a.TriangleCount - 1))]];
        }

        static void Check(GenerateOptions o)
        {
            if (o.SourceNeutral == null) throw new UsageException("--source-neutral is required");
            if (o.SourceShapes.Count == 0) throw new UsageException("--source-shapes is required");
            if (o.TargetNeutral == null) throw new UsageException("--target-neutral is required");
            if (o.OutputFolder == null) throw new UsageException("--out is required");
            foreach (var f in new[] { o.SourceNeutral, o.TargetNeutral, o.MarkersPath, o.MapPath })
            {
                if (f == null) continue;
                if (Directory.Exists(f)) throw new UsageException($"{f} is a folder, not a file");
                if (!File.Exists(f)) throw new UsageException($"{f}: no such file");
            }
            if (!(o.PinTolerance >= 0 && o.PinTolerance < 1)) throw new UsageException("--pin-tolerance must be in [0, 1)");
        }
    }
}
