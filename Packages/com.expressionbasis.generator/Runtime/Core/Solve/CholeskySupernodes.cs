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
        /// <summary>The widest supernode's column count and the most rows of any (the factorization's scratch).</summary>
        public int MaxRows { get; }

        double[] _scratch;

        /// <summary>A panel array of <see cref="PanelSize"/> for one factorization (the last one's,
        /// given back with <see cref="Return"/>, where there is one: the correspondence's rounds
        /// factor one after another, and a fresh 20 MB array each time cost the kernel's zeroing of
        /// its pages); its contents are the caller's to overwrite.</summary>
        public double[] Rent() => System.Threading.Interlocked.Exchange(ref _scratch, null) ?? new double[PanelSize];

        public void Return(double[] panel) => _scratch = panel;

        public CholeskySupernodes(CholeskySymbolic s)
        {
            int n = s.Size;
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

            // Each supernode's rows: those of its first column, from the rows of L (row k of L is
            // the reach of C(:, k), so k is appended to its columns in increasing order).
            var rowStart = RowStart = new int[count + 1];
            for (int t = 0; t < count; t++) rowStart[t + 1] = rowStart[t] + lp[First[t] + 1] - lp[First[t]];
            var rows = Rows = new int[rowStart[count]];
            var fill = new int[count];
            Array.Copy(rowStart, fill, count);
            var pattern = new int[n];
            var mark = new int[n];
            var cp = s.CColumns;
            var ci = s.CRows;
            for (int k = 0; k < n; k++)
            {
                int top = CholeskySymbolic.Reach(k, cp, ci, parent, pattern, mark);
                for (int t = top; t < n; t++)
                {
                    int i = pattern[t];
                    if (First[of[i]] == i) rows[fill[of[i]]++] = k;
                }
                if (First[of[k]] == k) rows[fill[of[k]]++] = k; // the diagonal (rows after it come from later k)
            }
            // The diagonal was appended when row k = the first column came, after the rows above it
            // in that column (none: L is lower), so each list is ascending and starts with it.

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
            var byRow = new int[n + 1]; // C's entries row by row (the lower triangle's columns)
            foreach (int i in ci) byRow[i + 1]++;
            for (int i = 0; i < n; i++) byRow[i + 1] += byRow[i];
            var next = new int[n];
            Array.Copy(byRow, next, n);
            var entries = new int[ci.Length];
            var column = new int[ci.Length];
            for (int k = 0; k < n; k++)
                for (int p = cp[k]; p < cp[k + 1]; p++) { entries[next[ci[p]]++] = p; column[p] = k; }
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
