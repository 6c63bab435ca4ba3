using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// `expression-basis bench`: times each phase of generate and the peak memory, and, in the
    /// same run and on the same input, a reference strategy that factors Gᵀ G once per
    /// expression (as published implementations do), so the ratio is measured, not quoted.
    /// </summary>
    public static class Bench
    {
        public const string Usage =
@"usage: expression-basis bench [generate's arguments]
       expression-basis bench --ict DIR [--no-reference] [--no-locality]
       expression-basis bench --ict-face DIR
       expression-basis bench --ict-head-face DIR
       expression-basis bench --suggest DIR
       expression-basis bench --ict-subdivided DIR

Runs generate and prints the time of each phase (read, gradient operator, factorization,
solve, write) and the peak memory. --ict DIR runs the ICT Face Model from DIR: its 57
expression meshes of the generic neutral onto neutral + Σ wᵢ (identityᵢ − neutral) over
identity000–009 with fixed seeded weights. Unless --no-reference, it then times a
per-expression factorization on the same input for comparison, and the sparse solve
(factor + all right-hand sides of the job's own system) against CHOLMOD's simplicial
Cholesky where the system has libcholmod 3 (Debian: libcholmod3).
--ict-face DIR times the different-topology path on the ICT face (vertices 0–9408): the
correspondence from the 68 landmarks onto a re-tessellated copy of a seeded identity, the
transfer of all 57 expressions through M against the same-topology transfer of that face,
and both again for a target with 4× the vertices (midpoint subdivision), then the whole head
onto that target; with the time of each round of the correspondence solver.
--ict-head-face DIR times what closure and locality add to the transfer: the whole ICT head
(57 expressions) onto a re-tessellated ICT face from the 68 landmarks, with closure and
locality off, each alone and both.
--suggest DIR times suggest-markers phase by phase: the whole ICT head (26,719 vertices) and its
68 landmarks onto a seeded identity's face re-tessellated and subdivided (37,280 vertices).
--ict-subdivided DIR measures the peak memory of generate on the ICT head and its 57
expressions subdivided twice (16× the triangles) onto the identity subdivided alike: generate
runs as a child process, alone and then two copies at once (Linux: peak read from /proc).";

        public static int Run(IReadOnlyList<string> args, TextWriter output, TextWriter err)
        {
            try
            {
                if (args.Count == 1 && (args[0] == "--help" || args[0] == "-h")) { output.WriteLine(Usage); return 0; }
                bool reference = !args.Contains("--no-reference");
                bool locality = !args.Contains("--no-locality");
                var rest = args.Where(a => a != "--no-reference" && (a != "--no-locality" || !args.Contains("--ict"))).ToList();
                GenerateOptions options;
                string temp = null;
                if (rest.Count >= 1 && rest[0] == "--ict-head-face")
                {
                    if (rest.Count != 2) throw new UsageException("--ict-head-face needs the folder of the ICT Face Model");
                    return HeadOntoFaceBench.Run(rest[1], output);
                }
                if (rest.Count >= 1 && rest[0] == "--ict-subdivided")
                {
                    if (rest.Count != 2) throw new UsageException("--ict-subdivided needs the folder of the ICT Face Model");
                    return SubdividedHeadBench.Run(rest[1], output, err);
                }
                if (rest.Count >= 1 && rest[0] == "--suggest")
                {
                    if (rest.Count != 2) throw new UsageException("--suggest needs the folder of the ICT Face Model");
                    return SuggestBench.Run(rest[1], output, err);
                }
                if (rest.Count >= 1 && rest[0] == "--ict-face")
                {
                    if (rest.Count != 2) throw new UsageException("--ict-face needs the folder of the ICT Face Model");
                    return IctFaceBench.Run(rest[1], output, err);
                }
                if (rest.Count >= 1 && rest[0] == "--ict")
                {
                    if (rest.Count != 2) throw new UsageException("--ict needs the folder of the ICT Face Model");
                    temp = Path.Combine(Path.GetTempPath(), "expression-basis-bench-" + Guid.NewGuid().ToString("N").Substring(0, 8));
                    options = IctOptions(rest[1], temp, err);
                    options.Locality = locality;
                }
                else options = CommandLine.ParseGenerate(rest);
                options.Quiet = true;
                try
                {
                    return Measure(options, reference, output, freshOutput: temp != null);
                }
                finally
                {
                    if (temp != null) try { Directory.Delete(temp, true); } catch (IOException) { }
                }
            }
            catch (Exception e)
            {
                return CommandLine.Report(e, err);
            }
        }

        static GenerateOptions IctOptions(string ict, string temp, TextWriter err)
        {
            IctFolder.Neutral(ict);
            var shapes = IctFolder.ExpressionFiles(ict);
            err.WriteLine($"ICT: building the seeded identity target (weights {string.Join(", ", IctTarget.Weights(10).Select(w => w.ToString("F3", System.Globalization.CultureInfo.InvariantCulture)))})");
            var target = IctTarget.Build(ict);
            var targetPath = Path.Combine(temp, "ict_target_neutral.obj");
            AtomicFile.WriteAllText(targetPath, MeshToString.Write(target, target.Positions));
            var o = new GenerateOptions
            {
                SourceNeutral = IctFolder.Neutral(ict),
                TargetNeutral = targetPath,
                OutputFolder = Path.Combine(temp, "out"),
            };
            o.SourceShapes.AddRange(shapes);
            return o;
        }

        const int MeasuredRuns = 3;

        /// <param name="freshOutput">Empty the output folder before each run (the ICT job's, in its own
        /// temporary folder; never a folder the user named): each run writes new files, as a first
        /// job and tools/time-generate.sh do. Over files already there, ext4 writes each replaced
        /// file's blocks out at the rename that replaces it (a guard for programs that rename
        /// without syncing): about 0.09 s more for the ICT job's 57 files on this machine.</param>
        static int Measure(GenerateOptions options, bool reference, TextWriter output, bool freshOutput = false)
        {
            // Warm-up on the same input so that JIT compilation is not counted as work.
            new GenerateJob().Run(GenerateCommand.Request(options));
            GC.Collect();
            GC.WaitForPendingFinalizers();
            // The fastest of three runs: on this 2-core machine one run's phases vary by up to 2x
            // from run to run (the machine's other work), and the fastest is the closest to the work.
            // Only one run's result is held at a time, so the peak memory is one job's.
            GenerateRequest request = null;
            GenerateResult job = null;
            var walls = new List<double>();
            List<KeyValuePair<string, double>> timings = null;
            List<KeyValuePair<string, long>> phaseAllocations = null;
            for (int run = 0; run < MeasuredRuns; run++)
            {
                request = null;
                job = null;
                if (freshOutput && Directory.Exists(options.OutputFolder)) Directory.Delete(options.OutputFolder, true);
                GC.Collect();
                GC.WaitForPendingFinalizers();
                request = GenerateCommand.Request(options);
                request.Transfer.AllocatedBytes = () => GC.GetTotalAllocatedBytes(true); // bytes per phase, all threads
                var clock = Stopwatch.StartNew();
                job = new GenerateJob().Run(request);
                walls.Add(clock.Elapsed.TotalSeconds);
                if (walls[run] > walls.Min()) continue;
                timings = job.Timings.ToList();
                phaseAllocations = job.Allocations.ToList();
            }
            double wall = walls.Min();
            var r = job.Transfer;
            var t = timings.ToDictionary(kv => kv.Key, kv => kv.Value);
            double Get(string k) => t.TryGetValue(k, out var v) ? v : 0;
            output.WriteLine($"mesh: {job.Target.VertexCount} vertices, {job.Target.TriangleCount} triangles, {r.ComponentCount} pieces; {job.ShapeNames.Count} expressions ({3 * job.ShapeNames.Count} right-hand sides)");
            output.WriteLine($"fixed: {r.PinnedCount} pinned, {r.AnchorCount} anchors, {r.IsolatedCount} isolated; {r.FreeVertexCount} unknowns; factor nnz {r.FactorNonZeros}");
            output.WriteLine($"cores: {Environment.ProcessorCount}");
            var allocations = phaseAllocations.ToDictionary(kv => kv.Key, kv => kv.Value);
            output.WriteLine("phase                 seconds  allocated MB");
            foreach (var kv in timings)
                output.WriteLine($"  {kv.Key,-20}{kv.Value,8:F3}" + (allocations.TryGetValue(kv.Key, out long bytes) ? $"{bytes / 1e6,14:F1}" : ""));
            // What the source gradients phase must allocate: its outputs, per shape 3 right-hand sides
            // and the fixed vertices' positions; anything beyond is the workers' buffers (one per
            // worker, not per shape or triangle) and constant-size objects.
            if (allocations.TryGetValue("source gradients", out long gradientBytes))
            {
                long outputs = (long)job.ShapeNames.Count * (3L * (8L * r.FreeVertexCount + 24) + 24L * job.TargetPositions.Length + 24);
                output.WriteLine($"source gradients: {gradientBytes / 1e6:F1} MB allocated, {outputs / 1e6:F1} MB of it the outputs " +
                                 $"({job.ShapeNames.Count} shapes × (3 right-hand sides of {r.FreeVertexCount} + {job.TargetPositions.Length} positions)), " +
                                 $"{(gradientBytes - outputs) / 1e6:F1} MB else (per worker: {request.Transfer.DegreeOfParallelism} × {job.SourceNeutral.TriangleCount} gradients = " +
                                 $"{request.Transfer.DegreeOfParallelism * job.SourceNeutral.TriangleCount * 72L / 1e6:F1} MB)");
            }
            // The text phases as throughput (the issue's yardstick: about 550 MB/s of OBJ over both
            // cores), and the machine's load, which every figure here depends on.
            long inBytes = new FileInfo(options.SourceNeutral).Length + new FileInfo(options.TargetNeutral).Length + job.Request.ShapeFiles.Sum(f => new FileInfo(f).Length);
            long outBytes = job.WrittenFiles.Where(File.Exists).Sum(f => new FileInfo(f).Length);
            output.WriteLine($"read: {job.Request.ShapeFiles.Count + 2} OBJ files, {inBytes / 1e6:F0} MB, {inBytes / 1e6 / Math.Max(Get("read"), 1e-9):F0} MB/s; " +
                             $"write: {job.WrittenFiles.Count} files, {outBytes / 1e6:F0} MB, {outBytes / 1e6 / Math.Max(Get("write"), 1e-9):F0} MB/s");
            output.WriteLine($"load average (1, 5, 15 min): {MachineLoad.Averages(3)} on {Environment.ProcessorCount} cores");
            double linear = Get("gradient operator") + Get("factorization") + Get("source gradients") + Get("solve");
            output.WriteLine($"operator + factorization + right-hand sides + solve: {linear:F3} s");
            output.WriteLine($"whole generate (read, solve, write): {wall:F3} s, the fastest of {MeasuredRuns} runs after a warm-up (all: {string.Join(", ", walls.Select(w => w.ToString("F3", System.Globalization.CultureInfo.InvariantCulture)))} s; the phases above are the fastest run's)");
            var process = Process.GetCurrentProcess();
            output.WriteLine($"peak memory (working set): {process.PeakWorkingSet64 / (1024.0 * 1024.0):F0} MiB");
            if (reference)
            {
                double perShape = ReferencePerShapeFactorization(job, options);
                double ours = Get("factorization") + Get("solve");
                output.WriteLine($"reference (factor once per expression): {perShape:F3} s for factorization + solve; ours {ours:F3} s; ratio {perShape / Math.Max(ours, 1e-9):F1}x");
            }
            if (reference) SolveBench.Run(job, options, output);
            return 0;
        }

        /// <summary>The published strategy: factor the same matrix again for each expression.</summary>
        static double ReferencePerShapeFactorization(GenerateResult job, GenerateOptions options)
        {
            var source = job.SourceNeutral;
            var target = job.Target;
            var shapes = job.SourceShapes;
            var clock = Stopwatch.StartNew();
            double solveSeconds = 0;
            foreach (var shape in shapes)
            {
                var one = DeformationTransfer.Run(new TransferInput
                {
                    SourceNeutral = source.Positions, SourceTriangles = source.Triangles, SourceShapes = new[] { shape },
                    TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
                }, new TransferOptions { Pin = options.Pin, PinTolerance = options.PinTolerance, Align = options.Align });
                foreach (var kv in one.Timings)
                    if (kv.Key == "factorization" || kv.Key == "solve") solveSeconds += kv.Value;
            }
            return solveSeconds;
        }
    }
}
