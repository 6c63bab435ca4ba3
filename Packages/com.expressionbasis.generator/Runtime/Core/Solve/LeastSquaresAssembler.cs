using System.Collections.Generic;
using ExpressionBasis.Geometry;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Accumulates weighted least-squares rows Σₖ aₖ x_{iₖ} ≈ r (one coefficient row shared by the
    /// three coordinates, r a 3-vector) into normal equations AᵀA x = Aᵀ r, with fixed unknowns
    /// moved to the right-hand side. Used by the correspondence solve, whose rows (smoothness,
    /// identity, closest point) are generic.
    /// </summary>
    public sealed class LeastSquaresAssembler
    {
        readonly int[] _column;     // unknown → column, −1 if fixed
        readonly Vec3[] _fixedValue;
        readonly CoordinateStorage<double> _coo;
        public double[] Rx { get; }
        public double[] Ry { get; }
        public double[] Rz { get; }
        public int Size { get; }

        public LeastSquaresAssembler(int[] column, int size, Vec3[] fixedValue, int capacity)
        {
            _column = column;
            _fixedValue = fixedValue;
            Size = size;
            _coo = new CoordinateStorage<double>(size, size, capacity);
            Rx = new double[size];
            Ry = new double[size];
            Rz = new double[size];
        }

        /// <summary>Adds w (Σₖ coef[k] x[index[k]] − rhs)² for k &lt; count.</summary>
        public void AddRow(int[] index, double[] coef, int count, Vec3 rhs, double w)
        {
            // Fixed unknowns go to the right-hand side.
            Vec3 r = rhs;
            for (int k = 0; k < count; k++)
                if (_column[index[k]] < 0) r -= coef[k] * _fixedValue[index[k]];
            for (int k = 0; k < count; k++)
            {
                int ck = _column[index[k]];
                if (ck < 0 || coef[k] == 0) continue;
                double a = w * coef[k];
                Rx[ck] += a * r.X;
                Ry[ck] += a * r.Y;
                Rz[ck] += a * r.Z;
                for (int l = 0; l < count; l++)
                {
                    int cl = _column[index[l]];
                    if (cl < ck || coef[l] == 0) continue;
                    _coo.At(ck, cl, a * coef[l]);
                }
            }
        }

        /// <summary>Ensures a (possibly zero) diagonal entry for every column, so that diagonal
        /// terms can be added later in place.</summary>
        public void AddDiagonalStructure()
        {
            for (int c = 0; c < Size; c++) _coo.At(c, c, 0);
        }

        public CompressedColumnStorage<double> Matrix() => CompressedColumnStorage<double>.OfIndexed(_coo, false);

        /// <summary>Positions of each column's diagonal entry in a column-compressed matrix.</summary>
        public static int[] DiagonalPositions(CompressedColumnStorage<double> a)
        {
            var d = new int[a.ColumnCount];
            for (int c = 0; c < a.ColumnCount; c++)
            {
                d[c] = -1;
                for (int p = a.ColumnPointers[c]; p < a.ColumnPointers[c + 1]; p++)
                    if (a.RowIndices[p] == c) { d[c] = p; break; }
            }
            return d;
        }
    }
}
