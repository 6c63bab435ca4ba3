using System;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;
using ExpressionBasis.Solve;
using NUnit.Framework;
using static ExpressionBasis.Tests.Transfer.SliverGrid;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Thin triangles (issue 7, "Hardening"): a sliver must only change the result near itself.
    /// Beyond its 1-ring the transfer must stay within 2% of the largest displacement of the same
    /// transfer without it, for smallest-angle sines from 1e-2 to 1e-8 (<see cref="SliverGrid"/>).
    /// </summary>
    public class SliverTests
    {
        static readonly double[] Sines = SliverGrid.Sines;

        [Test]
        public void SmallestAngleSineIsTheConditioningMeasure()
        {
            double h = Math.Sqrt(3) / 2;
            Assert.That(Degeneracy.SmallestAngleSine(Vec3.Zero, new Vec3(1, 0, 0), new Vec3(0.5, h, 0)), Is.EqualTo(h).Within(1e-15), "equilateral: sin 60°");
            Assert.That(Degeneracy.SmallestAngleSine(Vec3.Zero, new Vec3(1, 0, 0), new Vec3(0, 1, 0)), Is.EqualTo(Math.Sqrt(0.5)).Within(1e-15), "right isosceles: sin 45°");
            Assert.That(Degeneracy.SmallestAngleSine(Vec3.Zero, new Vec3(2, 0, 0), new Vec3(1, 0, 0)), Is.EqualTo(0), "collinear");
            var (grid, _) = Grid();
            foreach (var sine in Sines)
            {
                var q = Sliver(grid, 5, 6, sine);
                Assert.That(Degeneracy.SmallestAngleSine(q[Id(5, 6)], q[Id(6, 6)], q[Id(6, 7)]), Is.EqualTo(sine).Within(1e-6 * sine), "the test's sliver");
            }
        }

        [TestCaseSource(nameof(Sines))]
        public void SliverInTheTargetChangesNothingOutsideItsRing(double sine)
        {
            var (grid, triangles) = Grid();
            var target = Sliver(grid, 5, 6, sine);
            var shape = Patch(grid);
            // Onto the grid itself the transfer reproduces the expression exactly: the reference.
            var result = TransferOne(grid, shape, target, triangles);
            var ring = OneRing(triangles, grid.Length, Id(5, 6), Id(6, 6), Id(6, 7));
            MeshAssert.AllFinite(result, $"sine {sine}");
            Assert.That(DeviationOutside(result, shape, grid, ring), Is.LessThanOrEqualTo(Allowed), $"sine {sine}");
        }

        [TestCaseSource(nameof(Sines))]
        public void SliverInTheSourceChangesNothingOutsideItsRing(double sine)
        {
            // The source is the slivered grid in the same smooth expression (sampled at its own
            // vertices); the target is the plain grid, whose exact counterpart is that expression
            // sampled at the grid's vertices. A sliver's V⁻¹ amplifies the expression's curvature
            // across it by 1/sine: its gradient must not reach the result.
            var (grid, triangles) = Grid();
            var source = Sliver(grid, 5, 6, sine);
            var result = TransferOne(source, Patch(source), grid, triangles);
            var ring = OneRing(triangles, grid.Length, Id(5, 6), Id(6, 6), Id(6, 7));
            MeshAssert.AllFinite(result, $"sine {sine}");
            Assert.That(DeviationOutside(result, Patch(grid), grid, ring), Is.LessThanOrEqualTo(Allowed), $"sine {sine}");
        }

        [TestCaseSource(nameof(Sines))]
        public void SliverInBothStillReproducesTheExpressionExactly(double sine)
        {
            // Source and target the same slivered grid: every remaining gradient is matched
            // exactly, so leaving the sliver out must keep the transfer exact, to round-off.
            var (grid, triangles) = Grid();
            var mesh = Sliver(grid, 5, 6, sine);
            var shape = Patch(mesh);
            var result = TransferOne(mesh, shape, mesh, triangles);
            var nowhere = new bool[mesh.Length];
            Assert.That(DeviationOutside(result, shape, mesh, nowhere), Is.LessThanOrEqualTo(1e-9), $"sine {sine}");
        }
    }
}
