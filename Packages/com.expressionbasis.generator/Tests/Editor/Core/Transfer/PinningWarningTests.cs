using System;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Solve;
using NUnit.Framework;
using static ExpressionBasis.Tests.Transfer.SliverGrid;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Issue 7, "Hardening": a source shape that moves every vertex (a whole-head identity taken
    /// from a folder with the expressions) leaves pinning nothing to hold and the other shapes
    /// shift. The transfer must say so, naming the shape, instead of doing it silently.
    /// </summary>
    public class PinningWarningTests
    {
        /// <summary>The grid's first <paramref name="count"/> vertices moved well beyond the pin tolerance.</summary>
        static Vec3[] MovesFirst(Vec3[] p, int count) =>
            p.Select((v, i) => i < count ? v + new Vec3(0, 0, 0.01 * (1 + v.X)) : v).ToArray();

        static TransferResult Run(Vec3[][] shapes, string[] names = null, bool pin = true)
        {
            var (grid, triangles) = Grid();
            return DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = grid, SourceTriangles = triangles, SourceShapes = shapes, ShapeNames = names,
                TargetNeutral = grid, TargetTriangles = triangles,
            }, new TransferOptions { Pin = pin });
        }

        [Test]
        public void AShapeThatMovesEveryVertexIsNamedWithWhatItDoesToPinning()
        {
            var (grid, _) = Grid();
            var whole = grid.Select(v => v + new Vec3(0.01 * v.Y, 0, 0.02)).ToArray();
            var result = Run(new[] { Patch(grid), whole }, new[] { "smile", "identity000" });
            Assert.That(result.PinnedCount, Is.EqualTo(0), "no vertex is still");
            Assert.That(result.Warnings, Has.Count.EqualTo(1));
            var warning = result.Warnings[0];
            Assert.That(warning, Does.Contain("'identity000'"));
            Assert.That(warning, Does.Contain($"moves {grid.Length} of the {grid.Length} source vertices (100%)"));
            // Without it, the patch leaves the grid's outside still: that many would be pinned.
            int stillWithout = Patch(grid).Zip(grid, (a, b) => (a - b).Length).Count(d => d <= 1e-6 * Bounds.Diagonal(grid));
            Assert.That(stillWithout, Is.GreaterThan(0));
            Assert.That(warning, Does.Contain($"pinning holds only 0 still target vertices ({stillWithout} without it)"));
            Assert.That(warning, Does.Contain("out of the source shapes"));
        }

        [Test]
        public void WithoutNamesTheShapeIsNamedByItsIndex()
        {
            var (grid, _) = Grid();
            var result = Run(new[] { Patch(grid), MovesFirst(grid, grid.Length) });
            Assert.That(result.Warnings, Has.Count.EqualTo(1));
            Assert.That(result.Warnings[0], Does.StartWith("source shape 1 moves"));
        }

        [TestCase(150, false)] // 88.8% of the 169 vertices
        [TestCase(153, true)]  // 90.5%
        public void OnlyAShapeThatMovesMoreThan90PercentIsNamed(int moved, bool warned)
        {
            var (grid, _) = Grid();
            var result = Run(new[] { MovesFirst(grid, moved) }, new[] { "wide" });
            Assert.That(result.Warnings.Count, Is.EqualTo(warned ? 1 : 0), string.Join("\n", result.Warnings));
            Assert.That(result.PinnedCount, Is.EqualTo(grid.Length - moved));
        }

        [Test]
        public void TheSampleHeadsExpressionsGiveNoWarningAndAnIdentityAmongThemDoes()
        {
            var source = Procedural.SourceNeutral();
            var shapes = Procedural.SourceShapes();
            var input = Procedural.SameTopology(source, shapes, source.Positions);
            var plain = DeformationTransfer.Run(input);
            Assert.That(plain.Warnings, Is.Empty);
            Assert.That(plain.PinnedCount, Is.GreaterThan(0));
            // A wider head among the expressions: it moves every vertex off the centre plane x = 0.
            var wider = source.Positions.Select(p => new Vec3(1.05 * p.X, p.Y, p.Z)).ToArray();
            var withIdentity = DeformationTransfer.Run(Procedural.SameTopology(source, shapes.Append(wider).ToList(), source.Positions));
            Assert.That(withIdentity.Warnings, Has.Count.EqualTo(1));
            TestContext.WriteLine(withIdentity.Warnings[0]);
            Assert.That(withIdentity.Warnings[0], Does.StartWith($"source shape {shapes.Count} moves"));
            Assert.That(withIdentity.Warnings[0], Does.Contain($"pinning holds only {withIdentity.PinnedCount} still target vertices ({plain.PinnedCount} without it)"));
            Assert.That(withIdentity.PinnedCount, Is.LessThan(plain.PinnedCount));
        }

        [Test]
        public void WithoutPinningThereIsNothingToWarnAbout()
        {
            var (grid, _) = Grid();
            Assert.That(Run(new[] { MovesFirst(grid, grid.Length) }, pin: false).Warnings, Is.Empty);
        }

        [Test]
        public void ShapeNamesMustMatchTheShapes()
        {
            var (grid, _) = Grid();
            Assert.Throws<ArgumentException>(() => Run(new[] { Patch(grid) }, new[] { "a", "b" }));
        }
    }
}
