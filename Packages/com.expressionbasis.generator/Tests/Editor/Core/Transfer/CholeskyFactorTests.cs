using System;
using System.Collections.Generic;
using System.Linq;
using CSparse;
using CSparse.Double.Factorization;
using CSparse.Storage;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Our sparse Cholesky (<see cref="CholeskySymbolic"/>, <see cref="CholeskyFactor"/>) and the
    /// blocked, parallel solve of <see cref="FactoredSystem"/> against CSparse's SparseCholesky
    /// with the same ordering on a random sparse symmetric positive definite matrix.
    /// </summary>
    public class CholeskyFactorTests
    {
        /// <summary>A grid Laplacian plus random couplings and a dominant diagonal, upper triangle only.</summary>
        static CompressedColumnStorage<double> RandomSpd(int n, int seed)
        {
            var random = new Random(seed);
            var entries = new Dictionary<(int, int), double>();
            void Add(int i, int j, double v)
            {
                if (i > j) (i, j) = (j, i);
                entries[(i, j)] = entries.TryGetValue((i, j), out var old) ? old + v : v;
            }
            var rowSum = new double[n];
            for (int i = 0; i < n; i++)
            {
                foreach (int j in new[] { i + 1, i + 17, random.Next(n) })
                {
                    if (j >= n || j == i) continue;
                    double v = -random.NextDouble();
                    Add(i, j, v);
                    rowSum[i] += -v;
                    rowSum[j] += -v;
                }
            }
            for (int i = 0; i < n; i++) Add(i, i, rowSum[i] + 0.1 + random.NextDouble());
            var coo = new CoordinateStorage<double>(n, n, entries.Count);
            foreach (var kv in entries) coo.At(kv.Key.Item1, kv.Key.Item2, kv.Value);
            return CompressedColumnStorage<double>.OfIndexed(coo, false);
        }

        [Test]
        public void SolvesAgreeWithCSparseForEveryBlockWidthAndThreadCount()
        {
            const int n = 700;
            var a = RandomSpd(n, 11);
            var reference = SparseCholesky.Create(a, ColumnOrdering.MinimumDegreeAtPlusA);
            var system = new FactoredSystem(a);
            Assert.That(system.FactorNonZeros, Is.EqualTo(reference.NonZerosCount), "same ordering, same fill");
            var random = new Random(5);
            foreach (int count in new[] { 1, 3, 4, 5, 9, 23 })
                foreach (int threads in new[] { 1, 2, 3 })
                {
                    var rhs = Enumerable.Range(0, count).Select(_ => Enumerable.Range(0, n).Select(__ => random.NextDouble() - 0.5).ToArray()).ToList();
                    var columns = rhs.Select(c => (double[])c.Clone()).ToList();
                    system.SolveInPlace(columns, threads);
                    for (int c = 0; c < count; c++)
                    {
                        var expected = new double[n];
                        reference.Solve(rhs[c], expected);
                        double scale = expected.Max(Math.Abs);
                        for (int i = 0; i < n; i++)
                            Assert.That(columns[c][i], Is.EqualTo(expected[i]).Within(1e-12 * scale), $"{count} columns on {threads} threads: column {c}, row {i}");
                        // And it solves the system: A x = b (A symmetric, upper stored).
                        var ax = new double[n];
                        for (int j = 0; j < n; j++)
                            for (int p = a.ColumnPointers[j]; p < a.ColumnPointers[j + 1]; p++)
                            {
                                int i = a.RowIndices[p];
                                ax[i] += a.Values[p] * columns[c][j];
                                if (i != j) ax[j] += a.Values[p] * columns[c][i];
                            }
                        for (int i = 0; i < n; i++) Assert.That(ax[i], Is.EqualTo(rhs[c][i]).Within(1e-10), $"residual, column {c}, row {i}");
                    }
                }
        }

        /// <summary>A grid's Laplacian with random positive weights plus a positive diagonal:
        /// a bushy elimination tree, as the meshes give.</summary>
        static CompressedColumnStorage<double> RandomGrid(int side, int seed)
        {
            var random = new Random(seed);
            int n = side * side;
            var coo = new CoordinateStorage<double>(n, n, 3 * n);
            var diagonal = new double[n];
            for (int r = 0; r < side; r++)
                for (int c = 0; c < side; c++)
                {
                    int i = r * side + c;
                    foreach (int j in new[] { c + 1 < side ? i + 1 : -1, r + 1 < side ? i + side : -1 })
                    {
                        if (j < 0) continue;
                        double w = 0.5 + random.NextDouble();
                        coo.At(i, j, -w);
                        diagonal[i] += w;
                        diagonal[j] += w;
                    }
                }
            for (int i = 0; i < n; i++) coo.At(i, i, diagonal[i] + 0.01 * random.NextDouble());
            return CompressedColumnStorage<double>.OfIndexed(coo, false);
        }

        /// <summary>x with A x = <paramref name="rhs"/>, through <paramref name="f"/> (one right-hand side).</summary>
        static double[] Solve(CholeskyFactor f, double[] rhs)
        {
            int n = rhs.Length;
            var block = new double[n];
            f.Gather(rhs, block, 0, 1);
            f.SolveBlock(block, 1);
            var x = new double[n];
            f.Scatter(block, 0, 1, x);
            return x;
        }

        /// <summary><paramref name="x"/> is CSparse's solution of A x = <paramref name="rhs"/> (same ordering),
        /// entry by entry within <paramref name="tolerance"/> of its largest entry.</summary>
        static void AssertSolvesAsCSparse(CompressedColumnStorage<double> a, double[] rhs, double[] x, double tolerance)
        {
            var expected = new double[rhs.Length];
            SparseCholesky.Create(a, ColumnOrdering.MinimumDegreeAtPlusA).Solve(rhs, expected);
            double largest = expected.Max(Math.Abs);
            for (int i = 0; i < rhs.Length; i++) Assert.That(x[i], Is.EqualTo(expected[i]).Within(tolerance * largest), $"against CSparse, row {i}");
        }

        [Test]
        public void SubtreesFactoredOnTwoCoresGiveTheSameFactorToTheLastBit()
        {
            var a = RandomGrid(70, 2);
            var symbolic = new CholeskySymbolic(a);
            var one = new CholeskyFactor(symbolic, a, 1);
            var two = new CholeskyFactor(symbolic, a, 2);
            Assert.That(one.FactorWorkers, Is.EqualTo(1));
            Assert.That(two.FactorWorkers, Is.EqualTo(2), "a grid's elimination tree splits into two subtrees");
            int n = a.ColumnCount;
            var rhs = Enumerable.Range(0, n).Select(i => Math.Cos(0.1 * i)).ToArray();
            var x1 = Solve(one, rhs);
            var x2 = Solve(two, rhs);
            for (int i = 0; i < n; i++) Assert.That(x2[i], Is.EqualTo(x1[i]), $"row {i}");
            AssertSolvesAsCSparse(a, rhs, x2, 1e-12);
        }

        [Test]
        public void ValuesChangeWithoutANewAnalysis()
        {
            var a = RandomSpd(300, 3);
            var symbolic = new CholeskySymbolic(a);
            var b = a.Clone(true);
            for (int j = 0; j < b.ColumnCount; j++)
                for (int p = b.ColumnPointers[j]; p < b.ColumnPointers[j + 1]; p++)
                    if (b.RowIndices[p] == j) b.Values[p] += 5 + j % 7;
            var factor = new CholeskyFactor(symbolic, b);
            var rhs = Enumerable.Range(0, 300).Select(i => Math.Sin(i)).ToArray();
            AssertSolvesAsCSparse(b, rhs, Solve(factor, rhs), 1e-12);
        }

        /// <summary>The factorization by supernodes gives the up-looking one's L to rounding, entry by
        /// entry in the same places, on a grid (bushy tree, large supernodes at the top) and on the
        /// random matrix (small ones), and solves the system.</summary>
        [TestCase(60, true, 1)]
        [TestCase(60, true, 2)]
        [TestCase(700, false, 1)]
        [TestCase(700, false, 3)]
        public void BySupernodesTheSameFactorToRounding(int size, bool grid, int threads)
        {
            var a = grid ? RandomGrid(size, 4) : RandomSpd(size, 9);
            var symbolic = new CholeskySymbolic(a);
            var (supernodes, widest) = symbolic.SupernodeSizes();
            TestContext.WriteLine($"{symbolic.Size} columns, {supernodes} supernodes, the widest {widest} columns");
            if (grid) Assert.That(widest, Is.GreaterThan(16), "a grid's top separators are dense blocks");
            var rows = new CholeskyFactor(symbolic, a);
            var blocks = new CholeskyFactor(symbolic, a, threads, bySupernodes: true);
            if (grid && threads == 2) Assert.That(blocks.FactorWorkers, Is.EqualTo(2), "a grid's subtrees on two cores");
            rows.CopyEntries(out var r1, out var v1);
            blocks.CopyEntries(out var r2, out var v2);
            Assert.That(r2, Is.EqualTo(r1), "the same pattern, column by column");
            double largest = v1.Max(Math.Abs);
            for (int p = 0; p < v1.Length; p++) Assert.That(v2[p], Is.EqualTo(v1[p]).Within(1e-12 * largest), $"entry {p}");
            int n = symbolic.Size;
            var rhs = Enumerable.Range(0, n).Select(i => Math.Cos(0.3 * i)).ToArray();
            AssertSolvesAsCSparse(a, rhs, Solve(blocks, rhs), 1e-11);
        }

        [Test]
        public void BySupernodesAnIndefiniteMatrixIsRefusedAtTheSameColumn()
        {
            var a = RandomGrid(30, 5);
            var symbolic = new CholeskySymbolic(a);
            for (int p = a.ColumnPointers[400]; p < a.ColumnPointers[401]; p++)
                if (a.RowIndices[p] == 400) a.Values[p] = -1;
            var byRows = Assert.Throws<NotPositiveDefiniteException>(() => new CholeskyFactor(symbolic, a));
            var bySupernodes = Assert.Throws<NotPositiveDefiniteException>(() => new CholeskyFactor(symbolic, a, bySupernodes: true));
            Assert.That(bySupernodes.Column, Is.EqualTo(byRows.Column));
            Assert.That(bySupernodes.Message, Does.Contain("not positive definite"));
        }

        [Test]
        public void IndefiniteMatrixIsRefusedWithAMessage()
        {
            var a = RandomSpd(50, 7);
            for (int p = a.ColumnPointers[20]; p < a.ColumnPointers[21]; p++)
                if (a.RowIndices[p] == 20) a.Values[p] = -1;
            var e = Assert.Throws<InvalidOperationException>(() => new FactoredSystem(a));
            StringAssert.Contains("not positive definite", e.Message);
        }
    }
}
