using System;
using System.Collections.Generic;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Which rows of L the workers of a parallel factorization compute: disjoint subtrees of the
    /// elimination tree, grouped into one list per worker with about equal work, then the rest
    /// (the top of the tree, above them) in one list for afterwards. Row k of L depends only on
    /// rows below it in the tree and writes only into their columns, so the workers never touch
    /// each other's columns, and each column receives its entries in the same order as in the
    /// sequential factorization: the same L to the last bit.
    /// </summary>
    internal sealed class CholeskySchedule
    {
        /// <summary>Rows per worker, each in increasing order.</summary>
        public int[][] Workers { get; }
        /// <summary>The remaining rows, increasing, computed after the workers.</summary>
        public int[] Top { get; }

        CholeskySchedule(int[][] workers, int[] top) { Workers = workers; Top = top; }

        /// <summary>Splits the tree of <paramref name="parent"/> (parent[j] &gt; j, −1 at a root),
        /// with row j's work estimated as its column count squared, for <paramref name="threads"/>
        /// workers; one worker (all rows in Top) when that does not pay.</summary>
        public static CholeskySchedule For(int[] parent, int[] columnStart, int threads)
        {
            int n = parent.Length;
            var work = new double[n]; // of the subtree rooted at j
            for (int j = 0; j < n; j++)
            {
                double c = columnStart[j + 1] - columnStart[j];
                work[j] += c * c;
                if (parent[j] >= 0) work[parent[j]] += work[j];
            }
            double total = 0;
            for (int j = 0; j < n; j++) if (parent[j] < 0) total += work[j];
            if (threads < 2 || n < 1000) return Sequential(n);

            var children = new List<int>[n];
            for (int j = 0; j < n; j++)
                if (parent[j] >= 0) (children[parent[j]] ??= new List<int>()).Add(j);
            // Open the heaviest subtree (its root goes to the top, its children become candidates)
            // until the candidates share out among the workers within 5%, or the top holds half the work.
            var candidates = new List<int>();
            for (int j = 0; j < n; j++) if (parent[j] < 0) candidates.Add(j);
            var isTop = new bool[n];
            double topWork = 0;
            int[] bin = null;
            for (int step = 0; step < n; step++)
            {
                candidates.Sort((a, b) => work[b].CompareTo(work[a]));
                bin = Share(candidates, work, threads, out double largest);
                double ideal = (total - topWork) / threads;
                if (largest <= 1.05 * ideal) break;
                if (topWork > 0.5 * total) return Sequential(n);
                int heaviest = candidates[0];
                candidates.RemoveAt(0);
                isTop[heaviest] = true;
                double own = work[heaviest];
                if (children[heaviest] != null)
                    foreach (int c in children[heaviest]) { candidates.Add(c); own -= work[c]; }
                topWork += own;
                bin = null;
            }
            if (bin == null) return Sequential(n);

            // Each row belongs to its candidate root's worker, or to the top.
            var owner = new int[n];
            for (int j = 0; j < n; j++) owner[j] = -2;
            for (int c = 0; c < candidates.Count; c++) owner[candidates[c]] = bin[c];
            var counts = new int[threads + 1];
            for (int j = n - 1; j >= 0; j--)
            {
                if (isTop[j]) owner[j] = -1;
                else if (owner[j] == -2) owner[j] = owner[parent[j]];
                counts[owner[j] + 1]++;
            }
            var top = new int[counts[0]];
            var workers = new int[threads][];
            for (int w = 0; w < threads; w++) workers[w] = new int[counts[w + 1]];
            var fill = new int[threads + 1];
            for (int j = 0; j < n; j++)
            {
                int o = owner[j];
                if (o < 0) top[fill[0]++] = j;
                else workers[o][fill[o + 1]++] = j;
            }
            return new CholeskySchedule(workers, top);
        }

        static CholeskySchedule Sequential(int n)
        {
            var all = new int[n];
            for (int j = 0; j < n; j++) all[j] = j;
            return new CholeskySchedule(new int[0][], all);
        }

        /// <summary>Longest-first: each candidate (heaviest first) to the least loaded worker.</summary>
        static int[] Share(List<int> sorted, double[] work, int threads, out double largest)
        {
            var load = new double[threads];
            var bin = new int[sorted.Count];
            for (int c = 0; c < sorted.Count; c++)
            {
                int least = 0;
                for (int w = 1; w < threads; w++) if (load[w] < load[least]) least = w;
                bin[c] = least;
                load[least] += work[sorted[c]];
            }
            largest = 0;
            foreach (var l in load) largest = Math.Max(largest, l);
            return bin;
        }
    }
}
