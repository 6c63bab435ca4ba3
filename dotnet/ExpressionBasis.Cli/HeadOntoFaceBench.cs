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
    /// with closure and locality off, each alone, and both, in the same run (the configurations in turn, best of nine rounds each).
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
            // The four configurations take turns, round after round (the best of nine each): run one
            // after another, a configuration's five runs met whatever else the machine was doing then,
            // and the ratios moved by ±0.3 between otherwise equal runs.
            var configurations = new[] { ("neither", false, false), ("locality", false, true), ("closure", true, false), ("both", true, true) };
            var best = new TransferResult[configurations.Length];
            var bestSeconds = Enumerable.Repeat(double.MaxValue, configurations.Length).ToArray();
            var bestCpu = Enumerable.Repeat(double.MaxValue, configurations.Length).ToArray();
            for (int round = 0; round < Rounds; round++)
                for (int k = 0; k < configurations.Length; k++)
                {
                    var (_, closure, locality) = configurations[k];
                    double cpu = Cpu();
                    var r = Once(closure, locality);
                    cpu = Cpu() - cpu;
                    double s = Seconds(r);
                    if (s < bestSeconds[k]) { bestSeconds[k] = s; best[k] = r; }
                    bestCpu[k] = Math.Min(bestCpu[k], cpu);
                }
            output.WriteLine($"best of {Rounds} rounds, the configurations in turn; load average (1, 5, 15 min) {MachineLoad.Averages(3)}");
            for (int k = 0; k < configurations.Length; k++)
            {
                output.WriteLine($"{configurations[k].Item1,-9} transfer {bestSeconds[k]:F3} s = {bestSeconds[k] / bestSeconds[0]:F2}x the transfer without closure and locality " +
                                 $"(processor time {bestCpu[k]:F3} s = {bestCpu[k] / bestCpu[0]:F2}x); outputs {Fingerprint(best[k].Shapes):X16}");
                foreach (var kv in best[k].Timings) output.WriteLine($"    {kv.Key,-22}{kv.Value,8:F3}");
                if (best[k].Closure != null)
                {
                    int pairs = best[k].Closure.Pairs.Sum(p => p.Count), constraints = best[k].Closure.ConstraintCounts.Sum();
                    output.WriteLine($"    closure: {pairs} contact pairs, {constraints} constraints, {best[k].Closure.RowCount} rows; search {best[k].Closure.SearchSeconds:F3} s of work (from the start, beside the setup), plan {best[k].Closure.PlanSeconds:F3} s after the setup, solve {best[k].Closure.SolveSeconds:F3} s, check {best[k].Closure.CheckSeconds:F3} s");
                }
            }
            return 0;
        }

        const int Rounds = 9;

        /// <summary>FNV-1a over every output coordinate's bits: a change meant to be exact (a faster
        /// search, a shared loop) must leave each configuration's fingerprint as it was.</summary>
        static ulong Fingerprint(Vec3[][] shapes)
        {
            ulong h = 14695981039346656037UL;
            void Add(double x) { h = unchecked((h ^ (ulong)BitConverter.DoubleToInt64Bits(x)) * 1099511628211UL); }
            foreach (var shape in shapes)
                foreach (var p in shape) { Add(p.X); Add(p.Y); Add(p.Z); }
            return h;
        }
    }
}
