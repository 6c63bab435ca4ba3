using System;
using System.Collections.Generic;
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
        public int FactorNonZeros => _cholesky.NonZerosCount;

        public FactoredSystem(CompressedColumnStorage<double> upper)
        {
            Size = upper.ColumnCount;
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
        /// return. CSparse's Solve shares one workspace per factorization, so the columns are
        /// solved one after another.</summary>
        public void SolveInPlace(IReadOnlyList<double[]> columns)
        {
            var x = new double[Size];
            foreach (var b in columns)
            {
                if (Size == 0) continue;
                _cholesky.Solve(b, x);
                Array.Copy(x, b, Size);
            }
        }
    }
}
