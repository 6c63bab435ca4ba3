using System;
using System.Collections.Generic;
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
    /// <summary>
    /// `bench --ict-head-face`: what closure and locality cost (issue 8). The whole ICT head
    /// (56 pieces, 57 expressions) onto the ICT face of a seeded identity, re-tessellated (other
    /// topology), from the 68 landmarks; the correspondence once, then the transfer after it
    /// with closure and locality off, each alone, and both, in the same run (best of five each).
    /// </summary>
    public static class HeadOntoFaceBench
    {
        public static int Run(string ict, TextWriter output)
        {
            var full = ObjMesh.Read(IctFolder.Neutral(ict), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var files = IctFolder.ExpressionFiles(ict);
            var names = files.Select(Path.GetFileNameWithoutExtension).ToList();
            var shapes = files.Select(f => ObjMesh.Read(f, keepLayout: false).Positions).ToList();
            var identityFace = face.WithPositions(IctFace.ExtractPositions(IctTarget.Build(ict).Positions));
            var target = IctFace.Retessellate(identityFace, 7, out var permutation);
            var markers = IctFace.Landmarks(ict, permutation); // face vertices: the same indices in the head

            var clock = System.Diagnostics.Stopwatch.StartNew();
            var c = MeshCorrespondence.Compute(full.Positions, full.Triangles, target.Positions, target.Triangles, markers, "landmarks");
            double correspondence = clock.Elapsed.TotalSeconds;
            output.WriteLine($"ICT head: {full.VertexCount} vertices, {shapes.Count} expressions -> re-tessellated face: {target.VertexCount} vertices, {target.TriangleCount} triangles; cores {Environment.ProcessorCount}");
            output.WriteLine($"correspondence {correspondence:F3} s (once; not part of the figures below)");

            TransferResult Once(bool closure, bool locality) => DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = full.Positions, SourceTriangles = full.Triangles, SourceShapes = shapes, ShapeNames = names,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c), new TransferOptions { Closure = closure ? new ClosureOptions() : null, Locality = locality, Measure = false });
            // Work, not the report's residuals.
            static double Seconds(TransferResult r) => r.Timings.Where(kv => kv.Key != "measure").Sum(kv => kv.Value);
            Once(true, true); // warm-up (JIT)

            // Processor time as well as wall time: on a loaded machine the wall time of a run
            // depends on what else runs; the processor time it takes much less so.
            var process = System.Diagnostics.Process.GetCurrentProcess();
            double Cpu() { process.Refresh(); return process.TotalProcessorTime.TotalSeconds; }
            double plain = 0, plainCpu = 0;
            foreach (var (label, closure, locality) in new[] { ("neither", false, false), ("locality", false, true), ("closure", true, false), ("both", true, true) })
            {
                TransferResult best = null;
                double bestSeconds = double.MaxValue, bestCpu = double.MaxValue;
                for (int i = 0; i < 5; i++)
                {
                    double cpu = Cpu();
                    var r = Once(closure, locality);
                    cpu = Cpu() - cpu;
                    double s = Seconds(r);
                    if (s < bestSeconds) { bestSeconds = s; best = r; }
                    bestCpu = Math.Min(bestCpu, cpu);
                }
                if (label == "neither") { plain = bestSeconds; plainCpu = bestCpu; }
                output.WriteLine($"{label,-9} transfer {bestSeconds:F3} s = {bestSeconds / plain:F2}x the transfer without closure and locality " +
                                 $"(processor time {bestCpu:F3} s = {bestCpu / plainCpu:F2}x)");
                foreach (var kv in best.Timings) output.WriteLine($"    {kv.Key,-22}{kv.Value,8:F3}");
                if (best.Closure != null)
                {
                    int pairs = best.Closure.Pairs.Sum(p => p.Count), constraints = best.Closure.ConstraintCounts.Sum();
                    output.WriteLine($"    closure: {pairs} contact pairs, {constraints} constraints, {best.Closure.RowCount} rows; search {best.Closure.SearchSeconds:F3} s of work (from the start, beside the setup), plan {best.Closure.PlanSeconds:F3} s after the setup, solve {best.Closure.SolveSeconds:F3} s, check {best.Closure.CheckSeconds:F3} s");
                }
            }
            return 0;
        }
    }
}
