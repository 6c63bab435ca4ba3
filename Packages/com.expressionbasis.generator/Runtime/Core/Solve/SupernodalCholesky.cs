using System;
using System.Numerics;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The numeric factorization by supernodes (<see cref="CholeskySupernodes"/>), left-looking
    /// (Ng and Peyton 1993; Davis, Direct Methods, §9.1): each supernode's panel gathers C's
    /// entries, subtracts the products of the panels below it that reach its columns (each such
    /// descendant once per supernode, all its rows from there down at once), then factors itself
    /// densely. The updates are dense loops over contiguous columns instead of a scattered
    /// update per entry: where L's work is in large supernodes (the correspondence's fits: 96%
    /// of it in supernodes of 8 columns or more, 78% in 32 or more), this is several times
    /// faster than row by row. Independent subtrees on separate cores, as the up-looking order
    /// splits them (<see cref="CholeskySchedule"/>), the top after them. The same L as <see cref="CholeskyFactor"/>'s up-looking
    /// order to rounding, not to the bit: the transfer, whose outputs are byte-identical from run
    /// to run, keeps the up-looking one.
    /// </summary>
    internal static class SupernodalCholesky
    {
        /// <summary>Factors C = P A Pᵀ (A's stored values <paramref name="aValues"/>, each put straight into its
        /// panel through <see cref="CholeskySymbolic.CEntryOfA"/> and <see cref="CholeskySupernodes.PanelPlaceOfC"/>) into
        /// L stored column by column as the up-looking factorization stores it (<paramref name="rows"/>,
        /// <paramref name="values"/>, positions from <see cref="CholeskySymbolic.LColumns"/>), the supernodes
        /// of independent subtrees on up to <paramref name="threads"/> cores (<see cref="CholeskySchedule"/>'s
        /// split), the top after them on one. Returns the first column whose pivot is not positive, or −1.</summary>
        public static int Factor(CholeskySymbolic symbolic, CholeskySupernodes sn, double[] aValues, int[] rows, double[] values, int threads)
        {
            var split = sn.Split(symbolic, threads);
            var scratch = sn.Rent(split.Workers.Length + 1);
            try
            {
                var panel = scratch.Panel;
                Array.Clear(panel, 0, panel.Length);
                var place = sn.PanelPlaceOfC;
                var entry = symbolic.CEntryOfA;
                for (int p = 0; p < entry.Length; p++)
                    if (entry[p] >= 0) panel[place[entry[p]]] = aValues[p];
                int workers = split.Workers.Length;
                var heads = new int[workers + 1][];
                for (int w = 0; w <= workers; w++)
                {
                    heads[w] = scratch.Threads[w].Head;
                    for (int t = 0; t < sn.Count; t++) heads[w][t] = -1;
                }
                int failed = -1;
                if (workers > 0)
                {
                    var results = new int[workers];
                    System.Threading.Tasks.Parallel.For(0, workers, new System.Threading.Tasks.ParallelOptions { MaxDegreeOfParallelism = workers },
                        w => results[w] = Run(split.Workers[w], symbolic, sn, scratch, scratch.Threads[w], heads[w], null, rows, values));
                    foreach (int r in results) if (r >= 0 && (failed < 0 || r < failed)) failed = r;
                }
                if (failed < 0) failed = Run(split.Top, symbolic, sn, scratch, scratch.Threads[workers], heads[workers], workers > 0 ? heads : null, rows, values);
                return failed;
            }
            finally { sn.Return(scratch); }
        }

        /// <summary>
        /// The supernodes of <paramref name="order"/> (increasing), each: its panel less the updates of
        /// its descendants that wait in <paramref name="ownHead"/> (and, for the top, in every worker's
        /// <paramref name="allHeads"/>, whose lists the workers left there), then itself; a descendant
        /// that reaches further is linked into <paramref name="ownHead"/> for the next supernode it
        /// updates. Returns the first column whose pivot is not positive, or −1.
        /// </summary>
        static int Run(int[] order, CholeskySymbolic symbolic, CholeskySupernodes sn, CholeskySupernodes.Scratch scratch,
                       CholeskySupernodes.ThreadScratch own, int[] ownHead, int[][] allHeads, int[] rows, double[] values)
        {
            var panel = scratch.Panel;
            var next = scratch.Next;
            var position = scratch.Position;
            var first = sn.First;
            var of = sn.Of;
            var rowStart = sn.RowStart;
            var srows = sn.Rows;
            var panelStart = sn.PanelStart;
            var lp = symbolic.LColumns;
            var map = own.Map;
            var update = own.Update;

            foreach (int s in order)
            {
                int f = first[s], width = first[s + 1] - f, last = f + width - 1;
                int m = rowStart[s + 1] - rowStart[s], rs = rowStart[s], ps = panelStart[s];
                for (int r = 0; r < m; r++) map[srows[rs + r]] = r;

                for (int list = 0; list < (allHeads?.Length ?? 1); list++)
                {
                    var head = allHeads != null ? allHeads[list] : ownHead;
                    int d = head[s];
                    head[s] = -1;
                    while (d != -1)
                    {
                        int nextDescendant = next[d];
                        int md = rowStart[d + 1] - rowStart[d], rd = rowStart[d], pd = panelStart[d], wd = first[d + 1] - first[d];
                        int p1 = position[d], p2 = p1;
                        while (p2 + 1 < md && srows[rd + p2 + 1] <= last) p2++;
                        int k = p2 - p1 + 1, r = md - p1; // its rows within s's columns, and all from there down
                        // update(i, j) = Σ_c L_d(p1 + i, c) L_d(p1 + j, c), i ≥ j, Block columns j at a time
                        // (rows from the block's first down, at (j − j0)·(r − j0) + i − j0), then subtracted
                        // from s's panel: a buffer of Block × rows, whatever the supernodes' size.
                        for (int j0 = 0; j0 < k; j0 += Block)
                        {
                            int jn = Math.Min(Block, k - j0), height = r - j0;
                            Products(panel, pd + p1, md, wd, j0, jn, j0, r, update, -j0, height);
                            for (int j = j0; j < j0 + jn; j++)
                            {
                                int target = ps + (srows[rd + p1 + j] - f) * m, u = (j - j0) * height - j0;
                                for (int i = j; i < r; i++) panel[target + map[srows[rd + p1 + i]]] -= update[u + i];
                            }
                        }
                        if (p2 + 1 < md)
                        {
                            position[d] = p2 + 1;
                            int t = of[srows[rd + p2 + 1]];
                            next[d] = ownHead[t];
                            ownHead[t] = d;
                        }
                        d = nextDescendant;
                    }
                }

                // The panel itself, Block columns at a time (left-looking within the supernode): the
                // block less the products of the columns before it, then its own columns one by one.
                for (int c0 = 0; c0 < width; c0 += Block)
                {
                    int bw = Math.Min(Block, width - c0), len = m - c0;
                    if (c0 > 0)
                    {
                        Products(panel, ps, m, c0, c0, bw, c0, m, update, -c0, len);
                        for (int j = 0; j < bw; j++)
                        {
                            int column = ps + (c0 + j) * m, u = j * len - c0;
                            for (int i = c0 + j; i < m; i++) panel[column + i] -= update[u + i];
                        }
                    }
                    for (int c = c0; c < c0 + bw; c++)
                    {
                        int column = ps + c * m;
                        for (int c2 = c0; c2 < c; c2++)
                        {
                            int other = ps + c2 * m;
                            double l = panel[other + c];
                            if (l == 0) continue;
                            for (int i = c; i < m; i++) panel[column + i] -= panel[other + i] * l;
                        }
                        double pivot = panel[column + c];
                        if (!(pivot > 0)) return f + c;
                        pivot = Math.Sqrt(pivot);
                        panel[column + c] = pivot;
                        for (int i = c + 1; i < m; i++) panel[column + i] /= pivot;
                    }
                }
                if (m > width)
                {
                    position[s] = width;
                    int t = of[srows[rs + width]];
                    next[s] = ownHead[t];
                    ownHead[t] = s;
                }

                // Into L's columns: column f + c holds rows from its diagonal down.
                for (int c = 0; c < width; c++)
                {
                    int column = ps + c * m, to = lp[f + c];
                    for (int i = c; i < m; i++, to++)
                    {
                        rows[to] = srows[rs + i];
                        values[to] = panel[column + i];
                    }
                }
            }
            return -1;
        }

        /// <summary>Columns handled at once by <see cref="Products"/>.</summary>
        internal const int Block = 4;

        /// <summary>
        /// The dense products at the heart of both steps: for the panel columns c &lt; <paramref name="columns"/>
        /// (column c's entries from <paramref name="start"/> + c · <paramref name="stride"/>), each of
        /// S(i, j) = Σ_c P(i, c) P(<paramref name="jRow"/> + j, c) for j &lt; <paramref name="jCount"/> (at most
        /// <see cref="Block"/>) and i from <paramref name="iFrom"/> to <paramref name="iTo"/>, written to
        /// <paramref name="into"/>[<paramref name="offset"/> + j · <paramref name="jStride"/> + i]. Each S(i, j)
        /// is summed over c in order in a register: four columns of S and several rows side by side,
        /// each P(i, c) read once for four products (SIMD where the machine has it).
        /// </summary>
        static void Products(double[] panel, int start, int stride, int columns, int jRow, int jCount, int iFrom, int iTo,
                             double[] into, int offset, int jStride)
        {
            int lanes = Vector<double>.Count;
            int i = iFrom;
            if (jCount == Block && Vector.IsHardwareAccelerated)
            {
                for (; i + lanes <= iTo; i += lanes)
                {
                    Vector<double> s0 = Vector<double>.Zero, s1 = s0, s2 = s0, s3 = s0;
                    for (int c = 0, column = start; c < columns; c++, column += stride)
                    {
                        var x = new Vector<double>(panel, column + i);
                        int j = column + jRow;
                        s0 += x * panel[j];
                        s1 += x * panel[j + 1];
                        s2 += x * panel[j + 2];
                        s3 += x * panel[j + 3];
                    }
                    s0.CopyTo(into, offset + i);
                    s1.CopyTo(into, offset + jStride + i);
                    s2.CopyTo(into, offset + 2 * jStride + i);
                    s3.CopyTo(into, offset + 3 * jStride + i);
                }
            }
            if (i >= iTo) return;
            // The rest (or all, without SIMD: Mono's JIT, the Unity Editor's): column by column of P,
            // each entry of it read once for the jCount products, the sums kept in place (read along
            // P's columns, not across them).
            for (int j = 0; j < jCount; j++)
            {
                int to = offset + j * jStride;
                for (int r = i; r < iTo; r++) into[to + r] = 0;
            }
            for (int c = 0, column = start; c < columns; c++, column += stride)
            {
                int j0 = column + jRow;
                double l0 = panel[j0], l1 = jCount > 1 ? panel[j0 + 1] : 0, l2 = jCount > 2 ? panel[j0 + 2] : 0, l3 = jCount > 3 ? panel[j0 + 3] : 0;
                int t0 = offset, t1 = offset + jStride, t2 = offset + 2 * jStride, t3 = offset + 3 * jStride;
                switch (jCount)
                {
                    case 4:
                        for (int r = i; r < iTo; r++)
                        {
                            double x = panel[column + r];
                            into[t0 + r] += x * l0;
                            into[t1 + r] += x * l1;
                            into[t2 + r] += x * l2;
                            into[t3 + r] += x * l3;
                        }
                        break;
                    default:
                        for (int r = i; r < iTo; r++)
                        {
                            double x = panel[column + r];
                            into[t0 + r] += x * l0;
                            if (jCount > 1) into[t1 + r] += x * l1;
                            if (jCount > 2) into[t2 + r] += x * l2;
                        }
                        break;
                }
            }
        }
    }
}
