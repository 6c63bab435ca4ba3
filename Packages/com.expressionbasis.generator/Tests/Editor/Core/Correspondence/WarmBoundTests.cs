using System;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>The correspondence rounds bound each vertex's closest-point search by its last
    /// round's triangle (CorrespondenceSolver.WarmBound): the bounded search returns the very
    /// triangle and point of the unbounded one, with the normal and piece filters, for a last
    /// triangle near or far, facing away, in a piece not allowed, and at distance zero.</summary>
    public class WarmBoundTests
    {
        [Test]
        public void BoundedSearchFindsWhatTheFullSearchFinds()
        {
            var head = Procedural.SourceNeutral();
            var positions = head.Positions;
            var triangles = head.Triangles;
            int m = triangles.Length / 3;
            var tree = new TriangleTree(positions, triangles);
            var vertexPiece = MeshAdjacency.Pieces(positions.Length, triangles, null, out int pieces);
            var trianglePiece = Enumerable.Range(0, m).Select(t => vertexPiece[triangles[3 * t]]).ToArray();
            var allowed = Enumerable.Range(0, pieces).Select(i => i % 3 != 1).ToArray();
            double diagonal = Bounds.Diagonal(positions);
            var random = new Random(17);
            int bounded = 0;
            for (int q = 0; q < 6000; q++)
            {
                var query = positions[random.Next(positions.Length)];
                if (q % 10 != 0) query += 0.01 * diagonal * random.NextDouble() * RandomDirection.Next(random); // q % 10 == 0: on the surface
                var normal = q % 6 == 0 ? Vec3.Zero : RandomDirection.Next(random);
                double maxDistance = q % 4 == 0 ? 0.02 * diagonal : double.PositiveInfinity;
                bool byPiece = q % 5 < 2;
                int[] piece = byPiece ? trianglePiece : null;
                bool[] allow = byPiece ? allowed : null;
                // The last round's triangle: this query's own nearest a little way off, or any.
                int before = q % 7 == 0 ? -1
                    : q % 3 == 0 ? random.Next(m)
                    : tree.Closest(query + 0.003 * diagonal * RandomDirection.Next(random), normal, double.PositiveInfinity, piece, allow).Triangle;
                double bound = CorrespondenceSolver.WarmBound(before, query, normal, maxDistance, tree, piece, allow);
                Assert.That(bound, Is.LessThanOrEqualTo(maxDistance));
                if (bound < maxDistance) bounded++;
                var full = tree.Closest(query, normal, maxDistance, piece, allow);
                var warm = tree.Closest(query, normal, bound, piece, allow);
                string label = $"query {q}, last triangle {before}";
                Assert.That(warm.Triangle, Is.EqualTo(full.Triangle), label);
                if (!full.Found) continue;
                Assert.That(BitConverter.DoubleToInt64Bits(warm.Point.X), Is.EqualTo(BitConverter.DoubleToInt64Bits(full.Point.X)), label);
                Assert.That(BitConverter.DoubleToInt64Bits(warm.Point.Y), Is.EqualTo(BitConverter.DoubleToInt64Bits(full.Point.Y)), label);
                Assert.That(BitConverter.DoubleToInt64Bits(warm.Point.Z), Is.EqualTo(BitConverter.DoubleToInt64Bits(full.Point.Z)), label);
                Assert.That(warm.Distance, Is.EqualTo(full.Distance), label);
            }
            // Most searches are bounded (or the test would compare the full search with itself).
            Assert.That(bounded, Is.GreaterThan(3000), $"{bounded} of 6000 searches bounded");
        }
    }
}
