using System;
using CSparse;
using CSparse.Ordering;
using CSparse.Storage;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The symbolic half of a sparse Cholesky factorization P A Pᵀ = L Lᵀ of a symmetric positive
    /// definite matrix given by its upper triangle: the fill-reducing ordering (CSparse's AMD),
    /// the elimination tree and L's column structure (our own: CSparse keeps those internal), and
    /// where each stored entry of A lands in C = P A Pᵀ. It depends on A's pattern only, so matrices that
    /// differ in values alone (the correspondence's rounds, which add weights on the diagonal)
    /// share it and pay only for <see cref="CholeskyFactor"/>.
    /// </summary>
    public sealed class CholeskySymbolic
    {
        public int Size { get; }
        /// <summary>Row i of A is row <c>Inverse[i]</c> of C.</summary>
        internal int[] Inverse { get; }
        /// <summary>The upper triangle of C: column pointers and row indices.</summary>
        internal int[] CColumns { get; }
        internal int[] CRows { get; }
        /// <summary>For each stored entry of A, its place among C's values; −1 for an entry below the diagonal (ignored).</summary>
        internal int[] CEntryOfA { get; }
        /// <summary>The elimination tree of C (−1 at a root).</summary>
        internal int[] Parent { get; }
        /// <summary>Column pointers of L (n + 1): its non-zeros per column, diagonal first.</summary>
        internal int[] LColumns { get; }
        /// <summary>Number of stored entries of A (its pattern must not change).</summary>
        internal int EntryCount { get; }
        public int FactorNonZeros => LColumns[Size];

        CholeskySchedule _schedule;
        int _scheduleThreads;
        readonly object _scheduleLock = new object();

        CholeskySupernodes _supernodes;

        /// <summary>L's supernodes (for <see cref="SupernodalCholesky"/>), worked out on first use and kept.</summary>
        internal CholeskySupernodes Supernodes()
        {
            lock (_scheduleLock) return _supernodes ??= new CholeskySupernodes(this);
        }

        /// <summary>How many supernodes L has, and the widest one's columns (<see cref="CholeskySupernodes"/>).</summary>
        public (int count, int widest) SupernodeSizes()
        {
            var sn = Supernodes();
            int widest = 0;
            for (int t = 0; t < sn.Count; t++) widest = Math.Max(widest, sn.First[t + 1] - sn.First[t]);
            return (sn.Count, widest);
        }

        /// <summary>The rows' split among <paramref name="threads"/> workers, worked out once per thread count.</summary>
        internal CholeskySchedule Schedule(int threads)
        {
            lock (_scheduleLock)
            {
                if (_schedule == null || _scheduleThreads != threads)
                {
                    _schedule = CholeskySchedule.For(Parent, LColumns, threads);
                    _scheduleThreads = threads;
                }
                return _schedule;
            }
        }

        /// <summary>Analyses <paramref name="upper"/> (only entries on and above the diagonal are read),
        /// ordered by <paramref name="ordering"/> (a permutation; null: AMD on A + Aᵀ).</summary>
        public CholeskySymbolic(CompressedColumnStorage<double> upper, int[] ordering = null)
        {
            if (upper == null) throw new ArgumentNullException(nameof(upper));
            if (upper.RowCount != upper.ColumnCount) throw new ArgumentException("the matrix is not square", nameof(upper));
            int n = Size = upper.ColumnCount;
            ordering ??= AMD.Generate(upper, ColumnOrdering.MinimumDegreeAtPlusA);
            // (CSparse's AMD returns n + 1 entries; the first n are the permutation.)
            if (ordering.Length < n || !Permutation.IsValid(ordering, n)) throw new ArgumentException("not a permutation of the matrix's columns", nameof(ordering));
            var inverse = Inverse = new int[n];
            for (int k = 0; k < n; k++) inverse[ordering[k]] = k;

            // C's upper triangle: entry (i, j) of A goes to (min, max) of (inverse[i], inverse[j]).
            var ap = upper.ColumnPointers;
            var ai = upper.RowIndices;
            EntryCount = ap[n];
            var count = new int[n];
            for (int j = 0; j < n; j++)
                for (int p = ap[j]; p < ap[j + 1]; p++)
                    if (ai[p] <= j) count[Math.Max(inverse[ai[p]], inverse[j])]++;
            var cp = CColumns = new int[n + 1];
            for (int j = 0; j < n; j++) cp[j + 1] = cp[j] + count[j];
            var next = new int[n];
            Array.Copy(cp, next, n);
            var ci = CRows = new int[cp[n]];
            var entry = CEntryOfA = new int[EntryCount];
            for (int j = 0; j < n; j++)
            {
                int j2 = inverse[j];
                for (int p = ap[j]; p < ap[j + 1]; p++)
                {
                    int i = ai[p];
                    if (i > j) { entry[p] = -1; continue; }
                    int i2 = inverse[i];
                    int q = next[Math.Max(i2, j2)]++;
                    ci[q] = Math.Min(i2, j2);
                    entry[p] = q;
                }
            }

            Parent = EliminationTree(cp, ci, n);
            // L's column counts: row k of L has the pattern Reach(k) plus the diagonal.
            var lp = LColumns = new int[n + 1];
            var pattern = new int[n];
            var mark = new int[n];
            for (int k = 0; k < n; k++)
            {
                int top = Reach(k, cp, ci, Parent, pattern, mark);
                for (int t = top; t < n; t++) lp[pattern[t] + 1]++;
                lp[k + 1]++;
            }
            for (int j = 0; j < n; j++) lp[j + 1] += lp[j];
        }

        /// <summary>Liu's elimination tree of the symmetric matrix whose upper triangle is
        /// (cp, ci), with path compression through ancestor links (Davis §4.1; CSparse keeps its
        /// own internal).</summary>
        static int[] EliminationTree(int[] cp, int[] ci, int n)
        {
            var parent = new int[n];
            var ancestor = new int[n];
            for (int k = 0; k < n; k++)
            {
                parent[k] = -1;
                ancestor[k] = -1;
                for (int p = cp[k]; p < cp[k + 1]; p++)
                {
                    for (int i = ci[p]; i != -1 && i < k;)
                    {
                        int up = ancestor[i];
                        ancestor[i] = k;
                        if (up == -1) parent[i] = k;
                        i = up;
                    }
                }
            }
            return parent;
        }

        /// <summary>The non-zero pattern of row k of L: the rows reached from C(:, k)'s entries
        /// above the diagonal by walking up the elimination tree, each path pushed whole so that
        /// pattern[top..n) is in topological order. Returns top. <paramref name="mark"/>[i] == k + 1
        /// marks i as reached (so the array needs no clearing between rows).</summary>
        internal static int Reach(int k, int[] cp, int[] ci, int[] parent, int[] pattern, int[] mark)
        {
            int n = pattern.Length, top = n, stamp = k + 1;
            mark[k] = stamp;
            for (int p = cp[k]; p < cp[k + 1]; p++)
            {
                int i = ci[p];
                if (i > k) continue;
                int length = 0;
                for (; mark[i] != stamp; i = parent[i])
                {
                    pattern[length++] = i; // the path, stored at the front (below top, which it never reaches)
                    mark[i] = stamp;
                }
                while (length > 0) pattern[--top] = pattern[--length];
            }
            return top;
        }
    }
}
