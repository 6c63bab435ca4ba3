using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Cli
{
    /// <summary>`bench --ict-face`: the different-topology path, measured against the
    /// same-topology transfer of the same face in the same run.</summary>
    public static class IctFaceBench
    {
        public static int Run(string ict, TextWriter output, TextWriter err)
        {
            var full = ObjMesh.Read(IctFolder.Neutral(ict), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var files = IctFolder.ExpressionFiles(ict);
            var shapes = files.Select(f => IctFace.ExtractPositions(ObjMesh.Read(f, keepLayout: false).Positions)).ToList();
            var identityFace = IctFace.ExtractPositions(IctTarget.Build(ict).Positions);
            var sameTopology = face.WithPositions(identityFace);
            var retessellated = IctFace.Retessellate(sameTopology, 7, out var permutation);
            var markers = IctFace.Landmarks(ict, permutation);
            var sub = new MidpointSubdivision(retessellated.VertexCount, retessellated.Triangles);
            var subdivided = sub.Apply(retessellated.Positions);

            output.WriteLine($"ICT face: {face.VertexCount} vertices, {face.TriangleCount} triangles; {shapes.Count} expressions; 68 landmark markers; cores: {Environment.ProcessorCount}");
            // Warm-up (JIT) on the same input.
            Transfer(face, shapes, sameTopology.Positions, sameTopology.Triangles, null);

            var (referenceSeconds, reference) = Transfer(face, shapes, sameTopology.Positions, sameTopology.Triangles, null);
            output.WriteLine($"same topology (reference): transfer {referenceSeconds:F3} s");
            foreach (var kv in reference.Timings) output.WriteLine($"    {kv.Key,-20}{kv.Value,8:F3}");
            output.WriteLine($"    unknowns {reference.FreeVertexCount}, pinned {reference.PinnedCount}");

            foreach (var (label, positions, triangles) in new[]
            {
                ("re-tessellated", retessellated.Positions, retessellated.Triangles),
                ("re-tessellated, 4x vertices", subdivided, sub.Triangles),
            })
            {
                var (c, correspondence, processor, walls) = Correspond(() => MeshCorrespondence.Compute(face.Positions, face.Triangles, positions, triangles, markers, "landmarks"));
                var (seconds, result) = Transfer(face, shapes, positions, triangles, c);
                var last = c.Rounds.Last();
                output.WriteLine($"{label}: {positions.Length} vertices, {triangles.Length / 3} triangles; M has {c.Map.Count} pairs ({c.PropagatedTriangles} propagated)");
                output.WriteLine($"  correspondence {correspondence:F3} s wall, {processor:F3} s processor, load {MachineLoad.Averages()} ({c.Rounds.Count} rounds; fit distance mean {last.MeanDistance:E2}, max {last.MaxDistance:E2} x diagonal)");
                output.WriteLine($"    the fastest of {walls.Count} after a warm-up: {string.Join(", ", walls.Select(w => w.ToString("F3")))} s");
                WriteRounds(c, output);
                output.WriteLine($"  transfer through M {seconds:F3} s = {seconds / referenceSeconds:F2}x the same-topology transfer");
                foreach (var kv in result.Timings) output.WriteLine($"    {kv.Key,-20}{kv.Value,8:F3}");
                output.WriteLine($"    unknowns {result.FreeVertexCount}, pinned {result.PinnedCount}");
            }
            {
                // The whole head (every piece; the 68 landmarks mark the face) onto the 4x target.
                var (c, correspondence, processor, walls) = Correspond(() => MeshCorrespondence.Compute(full.Positions, full.Triangles, subdivided, sub.Triangles, markers, "landmarks"));
                var last = c.Rounds.Last();
                output.WriteLine($"whole head ({full.VertexCount} vertices) onto re-tessellated, 4x vertices ({subdivided.Length}): M has {c.Map.Count} pairs ({c.PropagatedTriangles} propagated)");
                output.WriteLine($"  correspondence {correspondence:F3} s wall, {processor:F3} s processor, load {MachineLoad.Averages()} ({c.Rounds.Count} rounds; fit distance mean {last.MeanDistance:E2}, max {last.MaxDistance:E2} x diagonal)");
                output.WriteLine($"    the fastest of {walls.Count} after a warm-up: {string.Join(", ", walls.Select(w => w.ToString("F3")))} s");
                WriteRounds(c, output);
            }
            output.WriteLine($"peak memory (working set): {Process.GetCurrentProcess().PeakWorkingSet64 / (1024.0 * 1024.0):F0} MiB");
            return 0;
        }

        const int CorrespondenceRuns = 3;
        static bool _warm;

        /// <summary>A correspondence timed as `bench --ict` times the job: one untimed run first (the
        /// JIT's work, once per process), then the fastest of three, each run's wall kept (this 2-core
        /// machine's speed varies from run to run); only one result held at a time.</summary>
        static (MeshCorrespondence c, double wall, double processor, List<double> walls) Correspond(Func<MeshCorrespondence> compute)
        {
            if (!_warm) { compute(); _warm = true; }
            MeshCorrespondence best = null;
            double bestWall = double.MaxValue, bestProcessor = 0;
            var walls = new List<double>();
            for (int run = 0; run < CorrespondenceRuns; run++)
            {
                GC.Collect();
                var cpu = Process.GetCurrentProcess().TotalProcessorTime;
                var clock = Stopwatch.StartNew();
                var c = compute();
                double wall = clock.Elapsed.TotalSeconds;
                double processor = (Process.GetCurrentProcess().TotalProcessorTime - cpu).TotalSeconds;
                walls.Add(wall);
                if (wall < bestWall) { best = c; bestWall = wall; bestProcessor = processor; }
            }
            return (best, bestWall, bestProcessor, walls);
        }

        /// <summary>The correspondence solver's rounds (the rest of the correspondence is building M).</summary>
        static void WriteRounds(MeshCorrespondence c, TextWriter output)
        {
            foreach (var r in c.Rounds)
                output.WriteLine($"    round w_C {r.ClosestPointWeight,6:G}: {r.Seconds:F3} s (closest points {r.ClosestPointSeconds:F3}, factor and solve {r.SolveSeconds:F3}), {r.ClosestPointCount} closest points, fit distance mean {r.MeanDistance:E2}");
            output.WriteLine($"    rounds {c.Rounds.Sum(r => r.Seconds):F3} s in all");
            output.WriteLine("    " + string.Join(", ", c.Timings.Select(kv => $"{kv.Key} {kv.Value:F3} s")));
        }

        /// <summary>Operator, factorization, right-hand sides and solve (not the measuring): the
        /// fastest of three runs, so another process's burst does not decide the ratio.</summary>
        static (double seconds, TransferResult result) Transfer(ObjMesh source, List<Vec3[]> shapes, Vec3[] target, int[] triangles, MeshCorrespondence c)
        {
            (double, TransferResult) best = (double.MaxValue, null);
            for (int i = 0; i < 3; i++)
            {
                var r = TransferOnce(source, shapes, target, triangles, c);
                if (r.seconds < best.Item1) best = r;
            }
            return best;
        }

        static (double seconds, TransferResult result) TransferOnce(ObjMesh source, List<Vec3[]> shapes, Vec3[] target, int[] triangles, MeshCorrespondence c)
        {
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source.Positions, SourceTriangles = source.Triangles, SourceShapes = shapes,
                TargetNeutral = target, TargetTriangles = triangles,
            }.Through(c));
            double seconds = result.Timings.Where(kv => kv.Key != "measure").Sum(kv => kv.Value);
            return (seconds, result);
        }
    }
}
