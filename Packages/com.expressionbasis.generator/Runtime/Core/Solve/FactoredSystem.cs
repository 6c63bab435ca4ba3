using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The sparse Cholesky factorization of (Gᵀ G)_ff with AMD fill-reducing ordering
    /// (<see cref="CholeskySymbolic"/>, <see cref="CholeskyFactor"/>), computed once and used for
    /// every right-hand side: all expressions × 3 coordinates, in blocks of <see cref="BlockWidth"/>.
    /// </summary>
    public sealed class FactoredSystem
    {
        /// <summary>Right-hand sides solved together: each entry of L is read once per block. Four
        /// keeps a block of a 20,000-unknown system (640 KB) near the core and most of the
        /// arithmetic in registers.</summary>
        public const int BlockWidth = 4;

        readonly CholeskyFactor _factor;
        public int Size { get; }
        public int FactorNonZeros => _factor?.Symbolic.FactorNonZeros ?? 0;
        /// <summary>Cores that factored independent subtrees side by side (1: one sequence).</summary>
        public int FactorWorkers => _factor?.FactorWorkers ?? 1;

        /// <summary>Factors <paramref name="upper"/> on at most <paramref name="maxThreads"/> cores
        /// (0: all); null (no unknowns) gives an empty system.</summary>
        public FactoredSystem(CompressedColumnStorage<double> upper, int maxThreads = 0)
        {
            Size = upper?.ColumnCount ?? 0;
            if (Size == 0) return;
            try
            {
                _factor = new CholeskyFactor(new CholeskySymbolic(upper), upper, maxThreads);
            }
            catch (NotPositiveDefiniteException e)
            {
                throw new InvalidOperationException(
                    "the transfer's normal matrix is not positive definite (a piece of the target has no fixed vertex, or its triangles are too thin): " + e.Message, e);
            }
        }

        /// <summary>Solves in place: each array is a right-hand side on entry and the solution on
        /// return. Blocks of columns are shared among at most <paramref name="maxThreads"/> workers
        /// (0: one per core), all reading the one factorization; each worker has one block buffer.</summary>
        public void SolveInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (buffer, first, width) =>
            {
                for (int r = 0; r < width; r++) _factor.Gather(columns[first + r], buffer, r, width);
                _factor.SolveBlock(buffer, width);
                for (int r = 0; r < width; r++) _factor.Scatter(buffer, r, width, columns[first + r]);
            });

        /// <summary>The factor, for closure's sparse forward solves (<see cref="CholeskyFactor.ForwardSparse"/>).</summary>
        public CholeskyFactor Factor => _factor;

        /// <summary>b ← L⁻¹ P b for each column: the first half of a solve, the result in the
        /// factor's order. With <see cref="BackwardInPlace"/> after it, the same as
        /// <see cref="SolveInPlace"/>; closure's constraints act between the two (<see cref="Closure"/>).</summary>
        public void ForwardInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (buffer, first, width) =>
            {
                for (int r = 0; r < width; r++) _factor.Gather(columns[first + r], buffer, r, width);
                _factor.ForwardBlock(buffer, width);
                for (int r = 0; r < width; r++) CholeskyFactor.Unpack(buffer, r, width, columns[first + r]);
            });

        /// <summary>y ← Pᵀ L⁻ᵀ y for each column (in the factor's order on entry): the second half.</summary>
        public void BackwardInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (buffer, first, width) =>
            {
                for (int r = 0; r < width; r++) CholeskyFactor.Pack(columns[first + r], buffer, r, width);
                _factor.BackwardBlock(buffer, width);
                for (int r = 0; r < width; r++) _factor.Scatter(buffer, r, width, columns[first + r]);
            });

        void ByBlocks(IReadOnlyList<double[]> columns, int maxThreads, Action<double[], int, int> work)
        {
            if (Size == 0 || columns.Count == 0) return;
            int blocks = (columns.Count + BlockWidth - 1) / BlockWidth;
            int threads = Math.Max(1, Math.Min(maxThreads > 0 ? maxThreads : Environment.ProcessorCount, blocks));
            int next = -1;
            void Work()
            {
                var buffer = new double[Size * BlockWidth];
                int b;
                while ((b = Interlocked.Increment(ref next)) < blocks)
                {
                    int first = b * BlockWidth;
                    work(buffer, first, Math.Min(BlockWidth, columns.Count - first));
                }
            }
            if (threads == 1) { Work(); return; }
            Parallel.For(0, threads, new ParallelOptions { MaxDegreeOfParallelism = threads }, _ => Work());
        }
    }
}
