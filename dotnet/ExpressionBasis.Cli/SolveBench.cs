using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using CSparse;
using CSparse.Double.Factorization;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// `bench`'s sparse-solve comparison: factor + all right-hand sides of the job's own normal
    /// system (kept by <see cref="TransferOptions.KeepLinearSystem"/>), ours on all cores and on
    /// one, against CHOLMOD's simplicial Cholesky where libcholmod is installed and against
    /// CSparse's SparseCholesky one right-hand side at a time. Each the fastest of five,
    /// interleaved, so that another process's burst does not decide a ratio.
    /// </summary>
    public static class SolveBench
    {
        const int Repeats = 5;

        public static void Run(GenerateResult job, GenerateOptions options, TextWriter output)
        {
            var kept = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = job.SourceNeutral.Positions, SourceTriangles = job.SourceNeutral.Triangles, SourceShapes = job.SourceShapes,
                TargetNeutral = job.Target.Positions, TargetTriangles = job.Target.Triangles,
            }, new TransferOptions { Pin = options.Pin, PinTolerance = options.PinTolerance, Align = options.Align, Closure = null, Locality = false, KeepLinearSystem = true });
            var system = kept.LinearSystem;
            if (system?.Matrix == null) { output.WriteLine("sparse solve: no unknowns"); return; }
            var a = system.Matrix;
            var b = system.RightHandSides;
            int n = a.ColumnCount;
            var cholmod = CholmodReference.TryLoad(out string why);
            double ours = double.MaxValue, oursOne = double.MaxValue, csparse = double.MaxValue, reference = double.MaxValue;
            long referenceNonZeros = 0;
            double[][] oursX = null, referenceX = null;
            int ourNonZeros = 0, workers = 1;
            try
            {
                for (int i = 0; i < Repeats; i++)
                {
                    foreach (int threads in new[] { 0, 1 })
                    {
                        var columns = b.Select(c => (double[])c.Clone()).ToArray();
                        var clock = Stopwatch.StartNew();
                        var f = new FactoredSystem(a);
                        f.SolveInPlace(columns, threads);
                        double s = clock.Elapsed.TotalSeconds;
                        ourNonZeros = f.FactorNonZeros;
                        if (threads == 0) workers = f.FactorWorkers;
                        if (threads == 0) { ours = Math.Min(ours, s); oursX = columns; }
                        else oursOne = Math.Min(oursOne, s);
                    }
                    {
                        var x = new double[n];
                        var clock = Stopwatch.StartNew();
                        var chol = SparseCholesky.Create(a, ColumnOrdering.MinimumDegreeAtPlusA);
                        foreach (var c in b) chol.Solve(c, x);
                        csparse = Math.Min(csparse, clock.Elapsed.TotalSeconds);
                    }
                    if (cholmod != null)
                    {
                        var (s, lnz, x) = cholmod.Solve(a, b);
                        if (s < reference) { reference = s; referenceNonZeros = lnz; referenceX = x; }
                    }
                }
            }
            finally { cholmod?.Dispose(); }

            output.WriteLine($"sparse solve (factor + {b.Length} right-hand sides, {n} unknowns; fastest of {Repeats}):");
            output.WriteLine($"  ours, {Environment.ProcessorCount} cores          {ours,8:F3} s   (factor nnz {ourNonZeros}, factored on {workers} cores)");
            output.WriteLine($"  ours, 1 core             {oursOne,8:F3} s");
            output.WriteLine($"  CSparse, 1 core, one right-hand side at a time {csparse:F3} s (the solve before: today's factorization, no blocks)");
            if (cholmod == null) { output.WriteLine($"  CHOLMOD simplicial: not run: {why}"); return; }
            double difference = 0, scale = 0;
            for (int c = 0; c < b.Length; c++)
                for (int i = 0; i < n; i++)
                {
                    difference = Math.Max(difference, Math.Abs(oursX[c][i] - referenceX[c][i]));
                    scale = Math.Max(scale, Math.Abs(referenceX[c][i]));
                }
            output.WriteLine($"  CHOLMOD {cholmod.Version} simplicial, 1 core {reference,8:F3} s   (its ordering; factor nnz {referenceNonZeros}); largest difference of the solutions {difference / Math.Max(scale, 1e-300):E1} x the largest value");
            output.WriteLine($"  ours / CHOLMOD: {ours / reference:F2}x ({Environment.ProcessorCount} cores), {oursOne / reference:F2}x (1 core)");
        }
    }
}
