using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The sparse Cholesky factorization of K = (Gᵀ G)_ff (<see cref="SimplicialCholesky"/>, AMD
    /// ordering), computed once and used for every right-hand side: all expressions × 3
    /// coordinates, solved in blocks of <see cref="BlockWidth"/> columns per pass over the factor,
    /// the blocks shared among the cores. A solve is x = Pᵀ L⁻ᵀ (L⁻¹ P b); its two halves are
    /// also offered apart (<see cref="ForwardInPlace"/>, <see cref="BackwardInPlace"/>) so that
    /// closure's constraints can act between them (<see cref="Closure"/>).
    /// </summary>
    public sealed class FactoredSystem
    {
        /// <summary>Right-hand sides per pass over L: enough to reuse each entry of L from cache
        /// several times, few enough that a block of rows stays in cache.</summary>
        public const int BlockWidth = 8;

        public SimplicialCholesky Factor { get; }
        public int Size { get; }
        public int FactorNonZeros => Factor?.NonZerosCount ?? 0;

        /// <summary>Factors <paramref name="upper"/>; null (no unknowns) gives an empty system.</summary>
        public FactoredSystem(CompressedColumnStorage<double> upper)
        {
            Size = upper?.ColumnCount ?? 0;
            if (Size == 0) return;
            try
            {
                Factor = new SimplicialCholesky(upper);
            }
            catch (Exception e) when (!(e is OutOfMemoryException))
            {
                throw new InvalidOperationException(
                    "the transfer's normal matrix is not positive definite (a piece of the target has no fixed vertex, or its triangles are too thin): " + e.Message, e);
            }
        }

        /// <summary>Solves in place: each array is a right-hand side on entry and the solution on
        /// return.</summary>
        public void SolveInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (block, width, start) =>
            {
                for (int c = 0; c < width; c++) Factor.Permute(columns[start + c], block, width, c);
                Factor.Forward(block, width);
                Factor.Backward(block, width);
                for (int c = 0; c < width; c++) Factor.Unpermute(block, width, c, columns[start + c]);
            });

        /// <summary>b ← L⁻¹ P b for each column: the first half of a solve; the result is in the
        /// factor's order.</summary>
        public void ForwardInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (block, width, start) =>
            {
                for (int c = 0; c < width; c++) Factor.Permute(columns[start + c], block, width, c);
                Factor.Forward(block, width);
                for (int c = 0; c < width; c++) Gather(block, width, c, columns[start + c]);
            });

        /// <summary>y ← Pᵀ L⁻ᵀ y for each column (in the factor's order on entry): the second half.</summary>
        public void BackwardInPlace(IReadOnlyList<double[]> columns, int maxThreads = 0) =>
            ByBlocks(columns, maxThreads, (block, width, start) =>
            {
                for (int c = 0; c < width; c++) Scatter(columns[start + c], block, width, c);
                Factor.Backward(block, width);
                for (int c = 0; c < width; c++) Factor.Unpermute(block, width, c, columns[start + c]);
            });

        void ByBlocks(IReadOnlyList<double[]> columns, int maxThreads, Action<double[], int, int> work)
        {
            if (Size == 0 || columns.Count == 0) return;
            int blocks = (columns.Count + BlockWidth - 1) / BlockWidth;
            int threads = Math.Max(1, Math.Min(maxThreads > 0 ? maxThreads : Environment.ProcessorCount, blocks));
            int next = -1;
            Parallel.For(0, threads, new ParallelOptions { MaxDegreeOfParallelism = threads }, w =>
            {
                var block = new double[Size * BlockWidth];
                int b;
                while ((b = Interlocked.Increment(ref next)) < blocks)
                {
                    int start = b * BlockWidth;
                    int width = Math.Min(BlockWidth, columns.Count - start);
                    work(block, width, start);
                }
            });
        }

        static void Gather(double[] block, int width, int c, double[] column)
        {
            for (int k = 0; k < column.Length; k++) column[k] = block[k * width + c];
        }

        static void Scatter(double[] column, double[] block, int width, int c)
        {
            for (int k = 0; k < column.Length; k++) block[k * width + c] = column[k];
        }
    }
}
