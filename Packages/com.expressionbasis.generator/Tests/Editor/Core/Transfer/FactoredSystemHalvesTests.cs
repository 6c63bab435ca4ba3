using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Tasks;
using CSparse;
using CSparse.Double.Factorization;
using CSparse.Storage;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>The factorization (<see cref="FactoredSystem"/>, <see cref="CholeskyFactor"/>) against CSparse's on the
    /// same matrices: a mesh Laplacian-like matrix, and one with entries spanning eight orders of
    /// magnitude (as slivers give); the split halves and the sparse forward solve against the whole.</summary>
    public class FactoredSystemHalvesTests
    {
        /// <summary>The upper triangle of a random sparse symmetric positive definite matrix: a
        /// grid graph's weighted Laplacian plus a diagonal shift, weights 10^[−spread, 0].</summary>
        static CompressedColumnStorage<double> Matrix(int side, double spread, int seed)
        {
            var random = new Random(seed);
            int n = side * side;
            var coo = new CoordinateStorage<double>(n, n, 8 * n);
            var diagonal = new double[n];
            void Edge(int i, int j)
            {
                double w = Math.Pow(10, -spread * random.NextDouble());
                coo.At(Math.Min(i, j), Math.Max(i, j), -w);
                diagonal[i] += w; diagonal[j] += w;
            }
            for (int r = 0; r < side; r++)
                for (int c = 0; c < side; c++)
                {
                    int v = r * side + c;
                    if (c + 1 < side) Edge(v, v + 1);
                    if (r + 1 < side) Edge(v, v + side);
                    if (c + 1 < side && r + 1 < side) Edge(v, v + side + 1);
                }
            for (int v = 0; v < n; v++) coo.At(v, v, diagonal[v] + 1e-3 * Math.Pow(10, -spread));
            return CompressedColumnStorage<double>.OfIndexed(coo, false);
        }

        static double[] RandomVector(int n, Random random) => Enumerable.Range(0, n).Select(_ => random.NextDouble() - 0.5).ToArray();

        static double RelativeDifference(double[] a, double[] b) =>
            Math.Sqrt(a.Zip(b, (x, y) => (x - y) * (x - y)).Sum() / b.Sum(y => y * y));

        [TestCase(1.0)]
        [TestCase(8.0)]
        public void SolvesAsCSparseDoesInBlocksAndOnBothCores(double spread)
        {
            var a = Matrix(40, spread, 3);
            int n = a.ColumnCount;
            var reference = SparseCholesky.Create(a, ColumnOrdering.MinimumDegreeAtPlusA);
            var system = new FactoredSystem(a);
            var random = new Random(5);
            // 19 columns: two whole blocks of 8 and a partial one.
            var columns = Enumerable.Range(0, 19).Select(_ => RandomVector(n, random)).ToList();
            var expected = columns.Select(b => { var x = new double[n]; reference.Solve(b, x); return x; }).ToList();
            var copies = columns.Select(b => (double[])b.Clone()).ToList();
            system.SolveInPlace(copies, 2);
            for (int c = 0; c < columns.Count; c++)
                Assert.That(RelativeDifference(copies[c], expected[c]), Is.LessThan(1e-9 * Math.Pow(10, spread / 2)), $"column {c}");
            Assert.That(system.FactorNonZeros, Is.EqualTo(reference.NonZerosCount));

            // The two halves apart give the same.
            var halves = columns.Select(b => (double[])b.Clone()).ToList();
            system.ForwardInPlace(halves, 2);
            system.BackwardInPlace(halves, 1);
            for (int c = 0; c < columns.Count; c++)
                Assert.That(RelativeDifference(halves[c], copies[c]), Is.LessThan(1e-12), $"column {c} by halves");
        }

        [Test]
        public void SparseForwardSolveEqualsTheDenseOneOverItsReach()
        {
            var a = Matrix(30, 2, 7);
            int n = a.ColumnCount;
            var system = new FactoredSystem(a);
            var indices = new List<int> { 17, 400, 401, 17 }; // a repeated index adds up
            var values = new List<double> { 0.5, -1, 2, 0.25 };
            var dense = new double[n];
            for (int t = 0; t < indices.Count; t++) dense[indices[t]] += values[t];
            var columns = new List<double[]> { dense };
            system.ForwardInPlace(columns);
            var one = new ParallelOptions { MaxDegreeOfParallelism = 1 };
            var (index, value) = system.Factor.ForwardSparse(new[] { indices.ToArray() }, new[] { values.ToArray() }, one)[0];
            // The same again: nothing is left behind from one solve to the next.
            var again = system.Factor.ForwardSparse(new[] { indices.ToArray() }, new[] { values.ToArray() }, one)[0];
            Assert.That(again.index, Is.EqualTo(index));
            Assert.That(again.value, Is.EqualTo(value));
            Assert.That(index, Is.Ordered.Ascending);
            Assert.That(index.Length, Is.LessThan(n / 2), "the reach, not the whole vector");
            var sparse = new double[n];
            for (int t = 0; t < index.Length; t++) sparse[index[t]] = value[t];
            Assert.That(RelativeDifference(sparse, columns[0]), Is.LessThan(1e-13));
        }

        [Test]
        public void ManySparseForwardSolvesInBlocksEqualEachAloneToTheLastBitAndTheDenseSolve()
        {
            var a = Matrix(30, 2, 7);
            int n = a.ColumnCount;
            var system = new FactoredSystem(a);
            var random = new Random(3);
            // 21 right-hand sides (two full blocks and a partial one), six entries each, some repeated.
            int count = 2 * CholeskyFactor.SparseBlockWidth + 5;
            var indices = new int[count][];
            var values = new double[count][];
            for (int i = 0; i < count; i++)
            {
                indices[i] = Enumerable.Range(0, 6).Select(_ => random.Next(n)).ToArray();
                indices[i][5] = indices[i][0];
                values[i] = Enumerable.Range(0, 6).Select(_ => random.NextDouble() - 0.5).ToArray();
            }
            var many = system.Factor.ForwardSparse(indices, values, new ParallelOptions { MaxDegreeOfParallelism = 2 });
            var one = new ParallelOptions { MaxDegreeOfParallelism = 1 };
            for (int i = 0; i < count; i++)
            {
                // Solved alone: a block of one, the other slots empty.
                var (index, value) = system.Factor.ForwardSparse(new[] { indices[i] }, new[] { values[i] }, one)[0];
                Assert.That(many[i].index, Is.EqualTo(index), $"right-hand side {i}: pattern");
                Assert.That(many[i].value, Is.EqualTo(value), $"right-hand side {i}: values");
                Assert.That(many[i].index.Length, Is.GreaterThan(0));
                // And against the dense forward solve.
                var dense = new double[n];
                for (int t = 0; t < indices[i].Length; t++) dense[indices[i][t]] += values[i][t];
                var columns = new List<double[]> { dense };
                system.ForwardInPlace(columns);
                var sparse = new double[n];
                for (int t = 0; t < index.Length; t++) sparse[index[t]] = value[t];
                Assert.That(RelativeDifference(sparse, columns[0]), Is.LessThan(1e-13), $"right-hand side {i}: against the dense solve");
            }
        }

        [Test]
        public void AMatrixThatIsNotPositiveDefiniteIsRefusedWithAMessage()
        {
            var coo = new CoordinateStorage<double>(2, 2, 3);
            coo.At(0, 0, 1); coo.At(0, 1, 2); coo.At(1, 1, 1);
            var e = Assert.Throws<InvalidOperationException>(() => new FactoredSystem(CompressedColumnStorage<double>.OfIndexed(coo, false)));
            Assert.That(e.Message, Does.Contain("not positive definite"));
        }
    }
}
