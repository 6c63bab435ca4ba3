using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The numeric half: L with P A Pᵀ = L Lᵀ (up-looking, row by row, Davis, Direct Methods for
    /// Sparse Linear Systems, §4.2; independent subtrees of the elimination tree on separate
    /// cores, <see cref="CholeskySchedule"/>), or by supernodes (<see cref="SupernodalCholesky"/>:
    /// the correspondence's fits), and solves of blocks of right-hand sides at once.
    /// <para>
    /// Why our own and not CSparse's SparseCholesky: CSparse keeps L private and solves one
    /// right-hand side at a time through a scratch vector inside the factorization object, so
    /// threads cannot share one and every right-hand side streams all of L through memory again.
    /// Here L is read-only after construction and a block of k right-hand sides, stored row by row
    /// (k values of one unknown side by side), reads each entry of L once per block. Each
    /// right-hand side undergoes the same operations in the same order as in CSparse's solve, so
    /// the results agree with it to the last bit for the same L.
    /// </para>
    /// </summary>
    public sealed class CholeskyFactor
    {
        readonly CholeskySymbolic _symbolic;
        int[] _rows;     // row index of each entry of L, by column, diagonal first (null once replaced)
        double[] _values;

        public CholeskySymbolic Symbolic => _symbolic;
        public int Size => _symbolic.Size;
        /// <summary>Cores that factored subtrees side by side (1: all rows in one sequence).</summary>
        public int FactorWorkers { get; private set; } = 1;

        /// <summary>Factors <paramref name="upper"/>, whose pattern must be the one
        /// <paramref name="symbolic"/> was made from; throws <see cref="NotPositiveDefiniteException"/>
        /// when a pivot is not positive.</summary>
        /// <param name="bySupernodes">False (the default): up-looking, row by row, the same L to the last
        /// bit whatever the thread count (the transfer's outputs are byte-identical from run to run and
        /// machine to machine). True: by supernodes (<see cref="SupernodalCholesky"/>), subtrees side by
        /// side as the up-looking order has them, several times faster where the fill forms large dense
        /// blocks (the correspondence's fits); L agrees to rounding, and with another thread count may
        /// differ in its last bits.</param>
        /// <param name="replaces">A factor of the same analysis that is no longer needed (the last round's):
        /// its arrays are reused for this one, and it must not be used again.</param>
        public CholeskyFactor(CholeskySymbolic symbolic, CompressedColumnStorage<double> upper, int maxThreads = 0, bool bySupernodes = false,
                              CholeskyFactor replaces = null)
        {
            _symbolic = symbolic ?? throw new ArgumentNullException(nameof(symbolic));
            if (upper == null) throw new ArgumentNullException(nameof(upper));
            if (upper.ColumnCount != symbolic.Size || upper.ColumnPointers[upper.ColumnCount] != symbolic.EntryCount)
                throw new ArgumentException("the matrix's pattern is not the analysed one", nameof(upper));
            int n = symbolic.Size;
            var lp = symbolic.LColumns;
            if (replaces != null && replaces._symbolic == symbolic && replaces._rows != null)
            {
                _rows = replaces._rows;
                _values = replaces._values;
                replaces._rows = null; // a stale factor fails at once rather than solving with another's values
                replaces._values = null;
            }
            else
            {
                _rows = new int[lp[n]];
                _values = new double[lp[n]];
            }
            if (bySupernodes) FactorizeBySupernodes(upper.Values, maxThreads > 0 ? maxThreads : Environment.ProcessorCount);
            else Factorize(upper.Values, maxThreads > 0 ? maxThreads : Environment.ProcessorCount);
        }

        /// <summary>Copies of L's entries as stored (column by column, diagonal first; positions from the
        /// symbolic analysis' column counts): to compare two factorizations entry by entry.</summary>
        public void CopyEntries(out int[] rows, out double[] values)
        {
            rows = (int[])_rows.Clone();
            values = (double[])_values.Clone();
        }

        void FactorizeBySupernodes(double[] aValues, int threads)
        {
            var s = _symbolic;
            var supernodes = s.Supernodes();
            int failed = SupernodalCholesky.Factor(s, supernodes, aValues, _rows, _values, threads);
            FactorWorkers = Math.Max(1, supernodes.Split(s, threads).Workers.Length);
            if (failed >= 0) throw new NotPositiveDefiniteException(failed);
        }

        void Factorize(double[] aValues, int threads)
        {
            var s = _symbolic;
            int n = s.Size;
            var cx = new double[s.CRows.Length];
            var entry = s.CEntryOfA;
            for (int p = 0; p < entry.Length; p++)
                if (entry[p] >= 0) cx[entry[p]] = aValues[p];
            var fill = new int[n]; // next free place in each column of L
            Array.Copy(s.LColumns, fill, n);

            var schedule = s.Schedule(threads);
            FactorWorkers = Math.Max(1, schedule.Workers.Length);
            var workspace = new Workspace(n);
            int failed = int.MaxValue;
            if (schedule.Workers.Length > 0)
            {
                Parallel.For(0, schedule.Workers.Length, new ParallelOptions { MaxDegreeOfParallelism = schedule.Workers.Length }, w =>
                {
                    var rows = schedule.Workers[w];
                    var own = w == 0 ? workspace : new Workspace(n);
                    foreach (int k in rows)
                        if (!FactorRow(k, cx, fill, own)) { InterlockedMin(ref failed, k); return; }
                });
            }
            if (failed == int.MaxValue)
                foreach (int k in schedule.Top)
                    if (!FactorRow(k, cx, fill, workspace)) { failed = k; break; }
            if (failed != int.MaxValue) throw new NotPositiveDefiniteException(failed);
        }

        static void InterlockedMin(ref int target, int value)
        {
            int seen;
            while (value < (seen = Volatile.Read(ref target)) && Interlocked.CompareExchange(ref target, value, seen) != seen) { }
        }

        /// <summary>One worker's scratch: row k of L scattered (zero between rows), its pattern, marks.</summary>
        sealed class Workspace
        {
            public readonly double[] X;
            public readonly int[] Pattern; // pattern of row k: Pattern[top..n) in topological order
            public readonly int[] Mark;    // Mark[i] == k + 1: i already on row k's pattern
            public Workspace(int n) { X = new double[n]; Pattern = new int[n]; Mark = new int[n]; }
        }

        /// <summary>Row k of L: solve L(0:k−1, 0:k−1) l = C(0:k−1, k) over row k's pattern, then
        /// the pivot. False when the pivot is not positive.</summary>
        bool FactorRow(int k, double[] cx, int[] fill, Workspace ws)
        {
            var s = _symbolic;
            int n = s.Size;
            var cp = s.CColumns;
            var ci = s.CRows;
            var lp = s.LColumns;
            var li = _rows;
            var lx = _values;
            var x = ws.X;
            var pattern = ws.Pattern;
            int top = CholeskySymbolic.Reach(k, cp, ci, s.Parent, pattern, ws.Mark);
            for (int p = cp[k]; p < cp[k + 1]; p++)
                if (ci[p] <= k) x[ci[p]] = cx[p];
            double d = x[k];
            x[k] = 0;
            for (; top < n; top++)
            {
                int i = pattern[top];
                double lki = x[i] / lx[lp[i]];
                x[i] = 0;
                int end = fill[i];
                for (int p = lp[i] + 1; p < end; p++) x[li[p]] -= lx[p] * lki;
                d -= lki * lki;
                int q = fill[i]++;
                li[q] = k;
                lx[q] = lki;
            }
            if (!(d > 0)) return false;
            int diagonal = fill[k]++;
            li[diagonal] = k;
            lx[diagonal] = Math.Sqrt(d);
            return true;
        }

        /// <summary>
        /// Solves A X = B for <paramref name="width"/> right-hand sides in place. <paramref name="block"/>
        /// holds them in C's row order, interleaved: entry (row i of C, right-hand side r) at
        /// i · width + r (use <see cref="Gather"/> and <see cref="Scatter"/>).
        /// </summary>
        public void SolveBlock(double[] block, int width)
        {
            ForwardBlock(block, width);
            BackwardBlock(block, width);
        }

        /// <summary>The first half of <see cref="SolveBlock"/>: y = L⁻¹ b.</summary>
        public void ForwardBlock(double[] block, int width)
        {
            if (width == 4) { ForwardBlock4(block); return; }
            int n = Size;
            var lp = _symbolic.LColumns;
            var li = _rows;
            var lx = _values;
            for (int j = 0; j < n; j++)
            {
                int p0 = lp[j], p1 = lp[j + 1], bj = j * width;
                double d = lx[p0];
                for (int r = 0; r < width; r++) block[bj + r] /= d;
                for (int p = p0 + 1; p < p1; p++)
                {
                    int bi = li[p] * width;
                    double l = lx[p];
                    for (int r = 0; r < width; r++) block[bi + r] -= l * block[bj + r];
                }
            }
        }

        /// <summary>The second half of <see cref="SolveBlock"/>: x = L⁻ᵀ y.</summary>
        public void BackwardBlock(double[] block, int width)
        {
            if (width == 4) { BackwardBlock4(block); return; }
            var lp = _symbolic.LColumns;
            var li = _rows;
            var lx = _values;
            for (int j = Size - 1; j >= 0; j--)
            {
                int p0 = lp[j], p1 = lp[j + 1], bj = j * width;
                for (int p = p0 + 1; p < p1; p++)
                {
                    int bi = li[p] * width;
                    double l = lx[p];
                    for (int r = 0; r < width; r++) block[bj + r] -= l * block[bi + r];
                }
                double d = lx[p0];
                for (int r = 0; r < width; r++) block[bj + r] /= d;
            }
        }

        /// <summary>
        /// w_i = L⁻¹ P b_i for many sparse b_i (<paramref name="indices"/>[i] and
        /// <paramref name="values"/>[i], in A's order; a repeated index adds up), each over the
        /// reach of its entries in the elimination tree only (the paths from them to the root), and
        /// returned sparse without its exact zeros, positions in C's order, increasing. Closure's
        /// constraint rows touch six vertices each; their reaches are a small part of the factor.
        /// The b are ordered by where they enter the tree and solved <see cref="SparseBlockWidth"/>
        /// at a time over the union of their reaches, so that each column of L on a shared path is
        /// read once per block, not once per b (the rows lie side by side on the lids and the
        /// lips: their paths to the root are nearly the same). Each w_i gets the same operations in
        /// the same order as solved alone: a column outside its own reach holds zero and changes nothing.
        /// </summary>
        public (int[] index, double[] value)[] ForwardSparse(int[][] indices, double[][] values, ParallelOptions parallel)
        {
            int count = indices.Length;
            var result = new (int[] index, double[] value)[count];
            var inverse = _symbolic.Inverse;
            var order = new int[count];
            var first = new int[count];
            for (int i = 0; i < count; i++)
            {
                order[i] = i;
                int f = int.MaxValue;
                foreach (int a in indices[i]) f = Math.Min(f, inverse[a]);
                first[i] = f;
            }
            Array.Sort(first, order);
            int blocks = (count + SparseBlockWidth - 1) / SparseBlockWidth;
            Parallel.For(0, blocks, parallel, () => new SparseBlockScratch(Size), (block, _, scratch) =>
            {
                int from = block * SparseBlockWidth, to = Math.Min(count, from + SparseBlockWidth);
                ForwardSparseBlock(order, from, to, indices, values, scratch, result);
                return scratch;
            }, _ => { });
            return result;
        }

        /// <summary>Right-hand sides per block of <see cref="ForwardSparse(int[][], double[][], ParallelOptions)"/>.</summary>
        public const int SparseBlockWidth = 8;

        void ForwardSparseBlock(int[] order, int from, int to, int[][] indices, double[][] values, SparseBlockScratch scratch,
                                (int[] index, double[] value)[] result)
        {
            var inverse = _symbolic.Inverse;
            var parent = _symbolic.Parent;
            var lp = _symbolic.LColumns;
            var li = _rows;
            var lx = _values;
            int width = SparseBlockWidth, k = to - from;
            var work = scratch.Work;
            var mark = scratch.Mark;
            if (++scratch.Stamp == int.MaxValue) { Array.Clear(mark, 0, mark.Length); scratch.Stamp = 1; }
            int stamp = scratch.Stamp;
            var reach = scratch.Reach;
            reach.Clear();
            for (int s = 0; s < k; s++)
            {
                var index = indices[order[from + s]];
                var value = values[order[from + s]];
                for (int t = 0; t < index.Length; t++)
                {
                    int j = inverse[index[t]];
                    work[j * width + s] += value[t];
                    for (; j != -1 && mark[j] != stamp; j = parent[j])
                    {
                        mark[j] = stamp;
                        reach.Add(j);
                    }
                }
            }
            reach.Sort(); // a child comes before its parent in the tree
            // Eight columns side by side, unrolled: the eight w_j stay in registers while the
            // column of L streams by (slots past k hold zero throughout).
            for (int q = 0; q < reach.Count; q++)
            {
                int j = reach[q];
                int p0 = lp[j], p1 = lp[j + 1], bj = j * SparseBlockWidth;
                double d = lx[p0];
                double w0 = work[bj] /= d, w1 = work[bj + 1] /= d, w2 = work[bj + 2] /= d, w3 = work[bj + 3] /= d;
                double w4 = work[bj + 4] /= d, w5 = work[bj + 5] /= d, w6 = work[bj + 6] /= d, w7 = work[bj + 7] /= d;
                if (w0 == 0 && w1 == 0 && w2 == 0 && w3 == 0 && w4 == 0 && w5 == 0 && w6 == 0 && w7 == 0) continue;
                for (int p = p0 + 1; p < p1; p++)
                {
                    int bi = li[p] * SparseBlockWidth;
                    double l = lx[p];
                    work[bi] -= l * w0; work[bi + 1] -= l * w1; work[bi + 2] -= l * w2; work[bi + 3] -= l * w3;
                    work[bi + 4] -= l * w4; work[bi + 5] -= l * w5; work[bi + 6] -= l * w6; work[bi + 7] -= l * w7;
                }
            }
            for (int s = 0; s < k; s++)
            {
                int nonzero = 0;
                for (int q = 0; q < reach.Count; q++) if (work[reach[q] * width + s] != 0) nonzero++;
                var index = new int[nonzero];
                var value = new double[nonzero];
                nonzero = 0;
                for (int q = 0; q < reach.Count; q++)
                {
                    int at = reach[q] * width + s;
                    if (work[at] == 0) continue;
                    index[nonzero] = reach[q];
                    value[nonzero++] = work[at];
                    work[at] = 0;
                }
                result[order[from + s]] = (index, value);
            }
        }

        /// <summary>One thread's working memory for a block of <see cref="ForwardSparse(int[][], double[][], ParallelOptions)"/>:
        /// <see cref="SparseBlockWidth"/> dense columns side by side (all zero between calls), a stamp per position.</summary>
        sealed class SparseBlockScratch
        {
            internal readonly double[] Work;
            internal readonly int[] Mark;
            internal int Stamp;
            internal readonly List<int> Reach = new List<int>();
            internal SparseBlockScratch(int size) { Work = new double[size * SparseBlockWidth]; Mark = new int[size]; }
        }

        /// <summary>Slot <paramref name="slot"/> of a block into a column in C's order (no permutation).</summary>
        public static void Unpack(double[] block, int slot, int width, double[] column)
        {
            for (int i = 0; i < column.Length; i++) column[i] = block[i * width + slot];
        }

        /// <summary>A column in C's order into slot <paramref name="slot"/> of a block (no permutation).</summary>
        public static void Pack(double[] column, double[] block, int slot, int width)
        {
            for (int i = 0; i < column.Length; i++) block[i * width + slot] = column[i];
        }

        /// <summary><see cref="ForwardBlock"/> for four right-hand sides, unrolled: the block used
        /// for most columns, written out so that a weaker JIT (Mono) keeps the four sums in registers.</summary>
        void ForwardBlock4(double[] b)
        {
            int n = Size;
            var lp = _symbolic.LColumns;
            var li = _rows;
            var lx = _values;
            for (int j = 0; j < n; j++)
            {
                int p0 = lp[j], p1 = lp[j + 1], bj = 4 * j;
                double d = lx[p0];
                double x0 = b[bj] / d, x1 = b[bj + 1] / d, x2 = b[bj + 2] / d, x3 = b[bj + 3] / d;
                b[bj] = x0; b[bj + 1] = x1; b[bj + 2] = x2; b[bj + 3] = x3;
                for (int p = p0 + 1; p < p1; p++)
                {
                    int bi = 4 * li[p];
                    double l = lx[p];
                    b[bi] -= l * x0;
                    b[bi + 1] -= l * x1;
                    b[bi + 2] -= l * x2;
                    b[bi + 3] -= l * x3;
                }
            }
        }

        /// <summary><see cref="BackwardBlock"/> for four right-hand sides, unrolled.</summary>
        void BackwardBlock4(double[] b)
        {
            var lp = _symbolic.LColumns;
            var li = _rows;
            var lx = _values;
            for (int j = Size - 1; j >= 0; j--)
            {
                int p0 = lp[j], p1 = lp[j + 1], bj = 4 * j;
                double x0 = b[bj], x1 = b[bj + 1], x2 = b[bj + 2], x3 = b[bj + 3];
                for (int p = p0 + 1; p < p1; p++)
                {
                    int bi = 4 * li[p];
                    double l = lx[p];
                    x0 -= l * b[bi];
                    x1 -= l * b[bi + 1];
                    x2 -= l * b[bi + 2];
                    x3 -= l * b[bi + 3];
                }
                double d = lx[p0];
                b[bj] = x0 / d; b[bj + 1] = x1 / d; b[bj + 2] = x2 / d; b[bj + 3] = x3 / d;
            }
        }

        /// <summary>Puts right-hand side <paramref name="rhs"/> (in A's order) into slot
        /// <paramref name="slot"/> of a block of <paramref name="width"/>.</summary>
        public void Gather(double[] rhs, double[] block, int slot, int width)
        {
            var inverse = _symbolic.Inverse;
            for (int i = 0; i < Size; i++) block[inverse[i] * width + slot] = rhs[i];
        }

        /// <summary>Takes slot <paramref name="slot"/> of a solved block back into A's order.</summary>
        public void Scatter(double[] block, int slot, int width, double[] solution)
        {
            var inverse = _symbolic.Inverse;
            for (int i = 0; i < Size; i++) solution[i] = block[inverse[i] * width + slot];
        }
    }

    /// <summary>A pivot of the Cholesky factorization was not positive: the matrix is not positive definite.</summary>
    public sealed class NotPositiveDefiniteException : Exception
    {
        public int Column { get; }
        public NotPositiveDefiniteException(int column)
            : base($"the matrix is not positive definite (pivot {column} of the ordered matrix is not positive)") { Column = column; }
    }
}
