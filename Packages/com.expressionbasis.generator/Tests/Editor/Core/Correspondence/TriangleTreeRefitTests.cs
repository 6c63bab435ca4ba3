using System;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// <see cref="TriangleTree.Refit"/>: a tree built on the neutral, refitted to an expression,
    /// answers the queries inside its query box as a tree built on the expression does.
    /// </summary>
    public class TriangleTreeRefitTests
    {
        [Test]
        public void ARefittedTreeFindsWhatATreeBuiltOnTheShapeFinds()
        {
            var mesh = Procedural.SourceNeutral();
            var neutral = mesh.Positions.ToArray();
            double diagonal = Bounds.Diagonal(neutral);
            var center = neutral.Aggregate(Vec3.Zero, (a, p) => a + p) / neutral.Length;
            // A smooth bulge that moves one side of the head by up to 5% of the diagonal.
            var shape = neutral.Select(p =>
            {
                double falloff = Math.Max(0, 1 - (p - center - new Vec3(0.2 * diagonal, 0, 0)).Length / (0.3 * diagonal));
                return p + 0.05 * diagonal * falloff * falloff * new Vec3(0.3, 1, -0.5).Normalized();
            }).ToArray();
            double moved = Enumerable.Range(0, neutral.Length).Max(v => (shape[v] - neutral[v]).Length);
            Assert.That(moved, Is.GreaterThan(0.01 * diagonal), "the shape moves");

            var built = new TriangleTree(shape, mesh.Triangles);
            var fromNeutral = new TriangleTree(neutral, mesh.Triangles);
            // The query box: a quarter of the head; the queries' balls inside it.
            var low = center - new Vec3(0.1, 0.2, 0.2) * diagonal;
            var high = center + new Vec3(0.3, 0.2, 0.2) * diagonal;
            double radius = 0.05 * diagonal;
            var refitted = fromNeutral.Refit(shape, low - new Vec3(radius, radius, radius), high + new Vec3(radius, radius, radius), moved);
            var whole = fromNeutral.Refit(shape, new Vec3(-1e9, -1e9, -1e9), new Vec3(1e9, 1e9, 1e9), moved);

            var random = new Random(5);
            int found = 0;
            for (int i = 0; i < 2000; i++)
            {
                var q = low + new Vec3(random.NextDouble() * (high.X - low.X), random.NextDouble() * (high.Y - low.Y), random.NextDouble() * (high.Z - low.Z));
                var expected = built.Closest(q, Vec3.Zero, radius);
                foreach (var (tree, name) in new[] { (refitted, "refitted for the box"), (whole, "refitted whole") })
                {
                    var hit = tree.Closest(q, Vec3.Zero, radius);
                    Assert.That(hit.Found, Is.EqualTo(expected.Found), $"query {i}, {name}: found");
                    if (!hit.Found) continue;
                    Assert.That(hit.Distance, Is.EqualTo(expected.Distance), $"query {i}, {name}: distance");
                    if (hit.Triangle == expected.Triangle)
                        Assert.That((hit.Point - expected.Point).Length, Is.EqualTo(0.0), $"query {i}, {name}: point");
                    Assert.That(tree.Normal(hit.Triangle), Is.EqualTo(built.Normal(hit.Triangle)), $"query {i}, {name}: normal at the shape");
                }
                if (expected.Found) found++;
            }
            Assert.That(found, Is.GreaterThan(200), "enough queries land near the surface to mean something");

            // Refitted again for another shape into the first refit's arrays: as a tree built on that shape.
            var other = neutral.Select(p => p + 0.03 * diagonal * new Vec3(Math.Sin(5 * p.Y / diagonal), 0, Math.Cos(7 * p.X / diagonal))).ToArray();
            double otherMoved = Enumerable.Range(0, neutral.Length).Max(v => (other[v] - neutral[v]).Length);
            var recycled = fromNeutral.Refit(other, low - new Vec3(radius, radius, radius), high + new Vec3(radius, radius, radius), otherMoved, recycle: refitted);
            var builtOther = new TriangleTree(other, mesh.Triangles);
            for (int i = 0; i < 1000; i++)
            {
                var q = low + new Vec3(random.NextDouble() * (high.X - low.X), random.NextDouble() * (high.Y - low.Y), random.NextDouble() * (high.Z - low.Z));
                var expected = builtOther.Closest(q, Vec3.Zero, radius);
                var hit = recycled.Closest(q, Vec3.Zero, radius);
                Assert.That(hit.Found, Is.EqualTo(expected.Found), $"query {i}, recycled: found");
                if (hit.Found) Assert.That(hit.Distance, Is.EqualTo(expected.Distance), $"query {i}, recycled: distance");
            }
            refitted = fromNeutral.Refit(shape, low - new Vec3(radius, radius, radius), high + new Vec3(radius, radius, radius), moved);

            // With a normal: the filter reads the refitted normals.
            for (int i = 0; i < 500; i++)
            {
                var q = low + new Vec3(random.NextDouble() * (high.X - low.X), random.NextDouble() * (high.Y - low.Y), random.NextDouble() * (high.Z - low.Z));
                var n = new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5);
                var expected = built.Closest(q, n, radius);
                var hit = refitted.Closest(q, n, radius);
                Assert.That(hit.Found, Is.EqualTo(expected.Found), $"query {i} with a normal: found");
                if (hit.Found) Assert.That(hit.Distance, Is.EqualTo(expected.Distance), $"query {i} with a normal: distance");
            }
        }
    }
}
