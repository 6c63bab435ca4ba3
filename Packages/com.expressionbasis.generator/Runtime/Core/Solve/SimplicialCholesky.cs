using System;
using System.Collections.Generic;
using CSparse;
using CSparse.Ordering;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// P K Pᵀ = L Lᵀ: an up-looking simplicial sparse Cholesky factorization (Davis, "Direct
    /// Methods for Sparse Linear Systems", cs_chol) with CSparse's AMD ordering.
    /// <para>Written here, not taken from CSparse's <c>SparseCholesky</c>, because the transfer
    /// needs what that class keeps private: the two triangular halves of a solve apart
    /// (<see cref="Forward"/>, <see cref="Backward"/>), so that closure's constraints act between
    /// them on the one factor (<see cref="Closure"/>), a forward solve of a sparse right-hand side
    /// over its reach only (<see cref="ForwardSparse"/>), and solves from several threads at
    /// once with no shared scratch vector. The ordering is CSparse's.</para>
    /// </summary>
    public sealed class SimplicialCholesky
    {
        public int Size { get; }
        readonly int[] _pinv;     // old index → position in the factor
        readonly int[] _parent;   // elimination tree
        readonly int[] _lp, _li;  // L by columns, the diagonal first in each
        readonly double[] _lx;
        public int NonZerosCount => _lp[Size];

        /// <summary>Factors the symmetric matrix of which <paramref name="a"/> holds at least the
        /// upper triangle (entries below the diagonal are ignored).</summary>
        public SimplicialCholesky(CompressedColumnStorage<double> a)
        {
            int n = Size = a.ColumnCount;
            var p = AMD.Generate(a, ColumnOrdering.MinimumDegreeAtPlusA);
            _pinv = new int[n];
            for (int k = 0; k < n; k++) _pinv[p != null ? p[k] : k] = k;
            PermuteUpper(a, _pinv, out var cp, out var ci, out var cx);
            _parent = EliminationTree(n, cp, ci);

            // Column counts: the pattern of row k of L is the reach of column k of C in the tree.
            var count = new int[n];
            var stack = new int[n];
            var mark = new int[n];
            for (int k = 0; k < n; k++) mark[k] = -1;
            for (int k = 0; k < n; k++)
            {
                int top = RowPattern(k, cp, ci, stack, mark);
                for (int q = top; q < n; q++) count[stack[q]]++;
                count[k]++;
            }
            _lp = new int[n + 1];
            for (int k = 0; k < n; k++) _lp[k + 1] = _lp[k] + count[k];
            _li = new int[_lp[n]];
            _lx = new double[_lp[n]];
            var next = new int[n];
            Array.Copy(_lp, next, n);
            var x = new double[n];
            for (int k = 0; k < n; k++) mark[k] = -1;
            for (int k = 0; k < n; k++)
            {
                int top = RowPattern(k, cp, ci, stack, mark);
                x[k] = 0;
                for (int q = cp[k]; q < cp[k + 1]; q++) if (ci[q] <= k) x[ci[q]] += cx[q];
                double d = x[k];
                x[k] = 0;
                for (; top < n; top++)
                {
                    int i = stack[top];
                    double lki = x[i] / _lx[_lp[i]];
                    x[i] = 0;
                    for (int q = _lp[i] + 1; q < next[i]; q++) x[_li[q]] -= _lx[q] * lki;
                    d -= lki * lki;
                    int slot = next[i]++;
                    _li[slot] = k;
                    _lx[slot] = lki;
                }
                if (!(d > 0)) throw new InvalidOperationException($"not positive definite (pivot {k} of {n} is {d:G3})");
                int diagonal = next[k]++;
                _li[diagonal] = k;
                _lx[diagonal] = Math.Sqrt(d);
            }
        }

        /// <summary>C = P A Pᵀ, upper triangle, by columns (cs_symperm).</summary>
        static void PermuteUpper(CompressedColumnStorage<double> a, int[] pinv, out int[] cp, out int[] ci, out double[] cx)
        {
            int n = a.ColumnCount;
            var ap = a.ColumnPointers; var ai = a.RowIndices; var ax = a.Values;
            cp = new int[n + 1];
            for (int j = 0; j < n; j++)
                for (int q = ap[j]; q < ap[j + 1]; q++)
                {
                    int i = ai[q];
                    if (i > j) continue;
                    cp[Math.Max(pinv[i], pinv[j]) + 1]++;
                }
            for (int j = 0; j < n; j++) cp[j + 1] += cp[j];
            var fill = new int[n];
            Array.Copy(cp, fill, n);
            ci = new int[cp[n]];
            cx = new double[cp[n]];
            for (int j = 0; j < n; j++)
                for (int q = ap[j]; q < ap[j + 1]; q++)
                {
                    int i = ai[q];
                    if (i > j) continue;
                    int i2 = pinv[i], j2 = pinv[j];
                    int slot = fill[Math.Max(i2, j2)]++;
                    ci[slot] = Math.Min(i2, j2);
                    cx[slot] = ax[q];
                }
        }

        /// <summary>The elimination tree of an upper-triangular pattern (cs_etree).</summary>
        static int[] EliminationTree(int n, int[] cp, int[] ci)
        {
            var parent = new int[n];
            var ancestor = new int[n];
            for (int k = 0; k < n; k++)
            {
                parent[k] = -1;
                ancestor[k] = -1;
                for (int q = cp[k]; q < cp[k + 1]; q++)
                    for (int i = ci[q]; i != -1 && i < k;)
                    {
                        int up = ancestor[i];
                        ancestor[i] = k;
                        if (up == -1) { parent[i] = k; break; }
                        i = up;
                    }
            }
            return parent;
        }

        /// <summary>The nonzero pattern of row k of L, in stack[top..n), in an order the
        /// up-looking step may use (cs_ereach); mark[i] == k flags the visited.</summary>
        int RowPattern(int k, int[] cp, int[] ci, int[] stack, int[] mark)
        {
            int n = Size, top = n;
            mark[k] = k;
            for (int q = cp[k]; q < cp[k + 1]; q++)
            {
                int i = ci[q];
                if (i > k) continue;
                int len = 0;
                for (; mark[i] != k; i = _parent[i])
                {
                    stack[len++] = i;
                    mark[i] = k;
                }
                while (len > 0) stack[--top] = stack[--len];
            }
            return top;
        }

        /// <summary>y = L⁻¹ P b for <paramref name="width"/> right-hand sides stored interleaved
        /// (entry i of column c at i·width + c): one pass over L for the whole block.</summary>
        public void Forward(double[] block, int width)
        {
            int n = Size;
            for (int j = 0; j < n; j++)
            {
                int start = _lp[j], end = _lp[j + 1];
                double inv = 1 / _lx[start];
                int bj = j * width;
                for (int c = 0; c < width; c++) block[bj + c] *= inv;
                for (int q = start + 1; q < end; q++)
                {
                    double l = _lx[q];
                    int bi = _li[q] * width;
                    for (int c = 0; c < width; c++) block[bi + c] -= l * block[bj + c];
                }
            }
        }

        /// <summary>x = Lᵀ⁻¹ y for an interleaved block (then <see cref="Unpermute"/>).</summary>
        public void Backward(double[] block, int width)
        {
            for (int j = Size - 1; j >= 0; j--)
            {
                int start = _lp[j], end = _lp[j + 1];
                int bj = j * width;
                for (int q = start + 1; q < end; q++)
                {
                    double l = _lx[q];
                    int bi = _li[q] * width;
                    for (int c = 0; c < width; c++) block[bj + c] -= l * block[bi + c];
                }
                double inv = 1 / _lx[start];
                for (int c = 0; c < width; c++) block[bj + c] *= inv;
            }
        }

        /// <summary>Column c of the block ← P <paramref name="column"/>.</summary>
        public void Permute(double[] column, double[] block, int width, int c)
        {
            for (int k = 0; k < Size; k++) block[_pinv[k] * width + c] = column[k];
        }

        /// <summary><paramref name="column"/> ← Pᵀ (column c of the block).</summary>
        public void Unpermute(double[] block, int width, int c, double[] column)
        {
            for (int k = 0; k < Size; k++) column[k] = block[_pinv[k] * width + c];
        }

        /// <summary>
        /// w = L⁻¹ P b for a sparse b (indices and values, old numbering), computed over the reach
        /// of b's entries in the elimination tree only; returned sparse, by increasing position
        /// in the factor. <paramref name="work"/> is Size long and all zero, and is left so.
        /// </summary>
        public (int[] index, double[] value) ForwardSparse(IReadOnlyList<int> indices, IReadOnlyList<double> values, double[] work, HashSet<int> reach)
        {
            reach.Clear();
            for (int t = 0; t < indices.Count; t++)
            {
                int j = _pinv[indices[t]];
                work[j] += values[t];
                for (; j != -1 && reach.Add(j); j = _parent[j]) { }
            }
            var order = new int[reach.Count];
            reach.CopyTo(order);
            Array.Sort(order); // a child comes before its parent in the tree
            foreach (int j in order)
            {
                int start = _lp[j], end = _lp[j + 1];
                double wj = work[j] /= _lx[start];
                if (wj == 0) continue;
                for (int q = start + 1; q < end; q++) work[_li[q]] -= _lx[q] * wj;
            }
            var value = new double[order.Length];
            for (int t = 0; t < order.Length; t++) { value[t] = work[order[t]]; work[order[t]] = 0; }
            return (order, value);
        }
    }
}
