using System;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// L's columns grouped into fundamental supernodes (Liu, Ng and Peyton 1993): runs of columns
    /// j, j + 1, … where each column's elimination-tree parent is the next, its only child, and
    /// its count one more than the next's, so that the run's columns share one row structure
    /// below their diagonal block. A supernode's columns are then one dense panel (its rows × its
    /// columns), and the factorization's updates dense products of panels
    /// (<see cref="SupernodalCholesky"/>). Worked out from the symbolic analysis once and kept with
    /// it (<see cref="CholeskySymbolic.Supernodes"/>): the correspondence's rounds share it.
    /// Fundamental supernodes keep L's pattern as it is (no explicit zeros), so the factor is
    /// stored column by column as the up-looking one is and its solves serve both.
    /// </summary>
    internal sealed class CholeskySupernodes
    {
        /// <summary>Supernode s is columns First[s] .. First[s + 1] − 1 (Count + 1 entries).</summary>
        public int[] First { get; }
        /// <summary>Each column's supernode.</summary>
        public int[] Of { get; }
        /// <summary>Supernode s's rows are Rows[RowStart[s] .. RowStart[s + 1]), ascending: its own columns, then the rows below.</summary>
        public int[] RowStart { get; }
        public int[] Rows { get; }
        /// <summary>Supernode s's panel (its rows × its columns, column by column) starts at PanelStart[s] of one array of PanelSize.</summary>
        public int[] PanelStart { get; }
        public int PanelSize { get; }
        /// <summary>For each entry of C (the permuted matrix's upper triangle), its place in the panels:
        /// entry (i, k), i ≤ k, is L's (row k, column i).</summary>
        public int[] PanelPlaceOfC { get; }
        public int Count => First.Length - 1;
        /// <summary>The most rows of any supernode (the factorization's update buffer holds a few columns of that).</summary>
        public int MaxRows { get; }

        /// <summary>One factorization's working memory: the panels, each supernode's place in the
        /// update lists, and each thread's own (<see cref="ThreadScratch"/>).</summary>
        internal sealed class Scratch
        {
            public readonly double[] Panel;
            public readonly int[] Next, Position;
            public readonly ThreadScratch[] Threads;
            public Scratch(CholeskySupernodes sn, int n, int threads)
            {
                Panel = new double[sn.PanelSize];
                Next = new int[sn.Count];
                Position = new int[sn.Count];
                Threads = new ThreadScratch[threads];
                for (int t = 0; t < threads; t++) Threads[t] = new ThreadScratch(sn, n);
            }
        }

        /// <summary>A thread's rows map, update buffer and list heads.</summary>
        internal sealed class ThreadScratch
        {
            public readonly double[] Update;
            public readonly int[] Map, Head;
            public ThreadScratch(CholeskySupernodes sn, int n)
            {
                Update = new double[SupernodalCholesky.Block * sn.MaxRows];
                Map = new int[n];
                Head = new int[sn.Count];
            }
        }

        Scratch _scratch;
        readonly int _size;

        /// <summary>Working memory for one factorization on <paramref name="threads"/> threads (the last
        /// one's, given back with <see cref="Return"/>, where there is one: the correspondence's rounds
        /// factor one after another, and fresh arrays of 20 MB and more each time cost the kernel's
        /// zeroing of their pages); its contents are the caller's to overwrite.</summary>
        public Scratch Rent(int threads)
        {
            var s = System.Threading.Interlocked.Exchange(ref _scratch, null);
            return s != null && s.Threads.Length == threads ? s : new Scratch(this, _size, threads);
        }

        public void Return(Scratch scratch) => _scratch = scratch;

        /// <summary>Which supernodes each worker factors (those whose first column is in its subtrees of
        /// <see cref="CholeskySymbolic.Schedule"/>: a supernode's descendants are its first column's), and
        /// the rest, the top, in increasing order each.</summary>
        internal sealed class Assignment
        {
            public int[][] Workers;
            public int[] Top;
        }

        Assignment _split;
        int _splitThreads;

        public Assignment Split(CholeskySymbolic symbolic, int threads)
        {
            lock (this)
            {
                if (_split != null && _splitThreads == threads) return _split;
                var schedule = symbolic.Schedule(threads);
                var owner = new int[_size];
                for (int j = 0; j < _size; j++) owner[j] = -1;
                for (int w = 0; w < schedule.Workers.Length; w++) foreach (int j in schedule.Workers[w]) owner[j] = w;
                var lists = new System.Collections.Generic.List<int>[schedule.Workers.Length + 1];
                for (int w = 0; w < lists.Length; w++) lists[w] = new System.Collections.Generic.List<int>();
                for (int t = 0; t < Count; t++)
                {
                    int o = owner[First[t]];
                    lists[o < 0 ? schedule.Workers.Length : o].Add(t);
                }
                var split = new Assignment { Workers = new int[schedule.Workers.Length][], Top = lists[schedule.Workers.Length].ToArray() };
                for (int w = 0; w < schedule.Workers.Length; w++) split.Workers[w] = lists[w].ToArray();
                _split = split;
                _splitThreads = threads;
                return split;
            }
        }

        public CholeskySupernodes(CholeskySymbolic s)
        {
            int n = _size = s.Size;
            var parent = s.Parent;
            var lp = s.LColumns;
            var children = new int[n];
            for (int j = 0; j < n; j++) if (parent[j] >= 0) children[parent[j]]++;
            var first = new System.Collections.Generic.List<int>();
            var of = Of = new int[n];
            for (int j = 0; j < n; j++)
            {
                bool continues = j > 0 && parent[j - 1] == j && children[j] == 1 && lp[j] - lp[j - 1] == lp[j + 1] - lp[j] + 1;
                if (!continues) first.Add(j);
                of[j] = first.Count - 1;
            }
            first.Add(n);
            First = first.ToArray();
            int count = Count;

            // C's entries row by row: row i's are the lower triangle's column i (entry (i, k), i ≤ k, is L's row k).
            var cp = s.CColumns;
            var ci = s.CRows;
            var byRow = new int[n + 1];
            foreach (int i in ci) byRow[i + 1]++;
            for (int i = 0; i < n; i++) byRow[i + 1] += byRow[i];
            var next = new int[n];
            Array.Copy(byRow, next, n);
            var entries = new int[ci.Length];
            var column = new int[ci.Length];
            for (int k = 0; k < n; k++)
                for (int p = cp[k]; p < cp[k + 1]; p++) { entries[next[ci[p]]++] = p; column[p] = k; }

            // Each supernode's rows: its own columns, then those below that C has in its columns or
            // its children (the supernodes whose last column's parent is its first) have below it —
            // the structure of its first column, assembled up the tree instead of row by row.
            var childHead = new int[count];
            var childNext = new int[count];
            for (int t = 0; t < count; t++) childHead[t] = -1;
            for (int t = count - 1; t >= 0; t--)
            {
                int up = parent[First[t + 1] - 1];
                if (up < 0) continue;
                childNext[t] = childHead[of[up]];
                childHead[of[up]] = t;
            }
            var rowStart = RowStart = new int[count + 1];
            for (int t = 0; t < count; t++) rowStart[t + 1] = rowStart[t] + lp[First[t] + 1] - lp[First[t]];
            var rows = Rows = new int[rowStart[count]];
            var seen = new int[n];
            for (int t = 0; t < count; t++)
            {
                int f = First[t], l = First[t + 1] - 1, at = rowStart[t], stamp = t + 1;
                for (int j = f; j <= l; j++) { rows[at++] = j; seen[j] = stamp; }
                int below = at;
                for (int j = f; j <= l; j++)
                    for (int q = byRow[j]; q < byRow[j + 1]; q++)
                    {
                        int k = column[entries[q]];
                        if (k > l && seen[k] != stamp) { seen[k] = stamp; rows[at++] = k; }
                    }
                for (int d = childHead[t]; d != -1; d = childNext[d])
                    for (int q = rowStart[d] + (First[d + 1] - First[d]); q < rowStart[d + 1]; q++)
                    {
                        int k = rows[q];
                        if (k > l && seen[k] != stamp) { seen[k] = stamp; rows[at++] = k; }
                    }
                if (at != rowStart[t + 1]) throw new InvalidOperationException($"supernode {t}: {at - rowStart[t]} rows, its first column has {rowStart[t + 1] - rowStart[t]}");
                Array.Sort(rows, below, at - below);
            }

            var panelStart = PanelStart = new int[count + 1];
            int maxRows = 0;
            for (int t = 0; t < count; t++)
            {
                int m = rowStart[t + 1] - rowStart[t], w = First[t + 1] - First[t];
                panelStart[t + 1] = panelStart[t] + m * w;
                maxRows = Math.Max(maxRows, m);
            }
            PanelSize = panelStart[count];
            MaxRows = maxRows;

            // Where each entry of C lands: (i, k) with i ≤ k is column i, row k of the lower triangle.
            var place = PanelPlaceOfC = new int[ci.Length];
            var map = new int[n];
            for (int t = 0; t < count; t++)
            {
                int m = rowStart[t + 1] - rowStart[t];
                for (int r = 0; r < m; r++) map[rows[rowStart[t] + r]] = r;
                for (int i = First[t]; i < First[t + 1]; i++)
                    for (int q = byRow[i]; q < byRow[i + 1]; q++)
                    {
                        int e = entries[q];
                        place[e] = panelStart[t] + (i - First[t]) * m + map[column[e]];
                    }
            }
        }
    }
}
