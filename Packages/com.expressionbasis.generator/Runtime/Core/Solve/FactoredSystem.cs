using System;
using System.Collections.Generic;
using System.Reflection;
using System.Threading;
using System.Threading.Tasks;
using CSparse;
using CSparse.Double.Factorization;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The sparse Cholesky factorization of (Gᵀ G)_ff with AMD fill-reducing ordering (CSparse),
    /// computed once and used for every right-hand side: all expressions × 3 coordinates.
    /// </summary>
    public sealed class FactoredSystem
    {
        readonly SparseCholesky _cholesky;
        public int Size { get; }
        public int FactorNonZeros => _cholesky?.NonZerosCount ?? 0;

        /// <summary>Factors <paramref name="upper"/>; null (no unknowns) gives an empty system.</summary>
        public FactoredSystem(CompressedColumnStorage<double> upper)
        {
            Size = upper?.ColumnCount ?? 0;
            if (Size == 0) return;
            try
            {
                _cholesky = SparseCholesky.Create(upper, ColumnOrdering.MinimumDegreeAtPlusA);
            }
            catch (Exception e) when (!(e is OutOfMemoryException))
            {
                throw new InvalidOperationException(
                    "the transfer's normal matrix is not positive definite (a piece of the target has no fixed vertex, or its triangles are too thin): " + e.Message, e);
            }
        }

        /// <summary>Solves in place: each array is a right-hand side on entry and the solution on
        /// return. Columns are shared among the cores, all from the one factorization.</summary>
        public void SolveInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0)
        {
            if (Size == 0 || columns.Count == 0) return;
            int threads = Math.Max(1, Math.Min(maxThreads > 0 ? maxThreads : Environment.ProcessorCount, columns.Count));
            var solvers = new SparseCholesky[threads];
            solvers[0] = _cholesky;
            for (int i = 1; i < threads; i++)
            {
                solvers[i] = WorkspaceCopy(_cholesky, Size);
                if (solvers[i] == null) { threads = 1; break; }
            }
            int next = -1;
            Parallel.For(0, threads, new ParallelOptions { MaxDegreeOfParallelism = threads }, w =>
            {
                var x = new double[Size];
                int c;
                while ((c = Interlocked.Increment(ref next)) < columns.Count)
                {
                    solvers[w].Solve(columns[c], x);
                    Array.Copy(x, columns[c], Size);
                }
            });
        }

        static readonly FieldInfo WorkspaceField =
            typeof(SparseCholesky).GetField("temp", BindingFlags.Instance | BindingFlags.NonPublic);
        static readonly MethodInfo Clone =
            typeof(object).GetMethod("MemberwiseClone", BindingFlags.Instance | BindingFlags.NonPublic);

        /// <summary>
        /// CSparse's Solve keeps its scratch vector inside the factorization object, so two threads
        /// cannot share one. A shallow copy with its own scratch vector shares the factor L and the
        /// permutation (read-only during Solve) — one factorization, one workspace per core. If a
        /// future CSparse renames the field, this returns null and the solve runs on one core.
        /// </summary>
        static SparseCholesky WorkspaceCopy(SparseCholesky chol, int n)
        {
            if (WorkspaceField == null || WorkspaceField.FieldType != typeof(double[]) || Clone == null) return null;
            if (!(WorkspaceField.GetValue(chol) is double[] existing) || existing.Length != n) return null;
            var copy = (SparseCholesky)Clone.Invoke(chol, null);
            WorkspaceField.SetValue(copy, new double[n]);
            return copy;
        }
    }
}
