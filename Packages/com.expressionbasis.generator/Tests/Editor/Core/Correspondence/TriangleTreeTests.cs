using System;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// The tree's closest points against a search of every triangle, with and without the normal
    /// filter (whose normal cones let a query skip whole nodes of triangles facing away), a
    /// distance bound and a piece filter, on the procedural head (lips, eyelids, eyes: surfaces
    /// facing every way, close together) plus a few degenerate triangles; and the search started
    /// from a hint (a nearby query's triangle, as an ICP's last round gives, or any triangle, or none).
    /// </summary>
    public class TriangleTreeTests
    {
        [Test]
        public void ClosestPointsAreThoseOfASearchOfEveryTriangle()
        {
            var head = Procedural.SourceNeutral();
            var p = head.Positions.ToList();
            var tri = head.Triangles.ToList();
            // Degenerate triangles (zero normal): a filtered query never accepts them.
            for (int k = 0; k < 5; k++)
            {
                int v = (k * 97) % head.VertexCount;
                tri.AddRange(new[] { v, v, (v + 1) % head.VertexCount });
            }
            // Slivers (an angle of 1e-7 to 1e-13 rad): their computed normals may point almost
            // anywhere, so the plane test must not rule them out (PlaneSlack).
            double size = Bounds.Diagonal(p.ToArray());
            for (int k = 0; k < 6; k++)
            {
                int v = (k * 131 + 7) % head.VertexCount;
                var a = p[v];
                var b = a + 0.05 * size * new Vec3(1, 0.3 * k, -0.2);
                var c = 0.5 * (a + b) + Math.Pow(10, -7 - k) * size * new Vec3(0.1, 1, 0.4);
                tri.AddRange(new[] { p.Count, p.Count + 1, p.Count + 2 });
                p.AddRange(new[] { a, b, c });
            }
            var positions = p.ToArray();
            var triangles = tri.ToArray();
            int m = triangles.Length / 3;
            var tree = new TriangleTree(positions, triangles);
            var vertexPiece = MeshAdjacency.Pieces(positions.Length, triangles, null, out int pieces);
            var trianglePiece = Enumerable.Range(0, m).Select(t => vertexPiece[triangles[3 * t]]).ToArray();
            Assume.That(pieces, Is.GreaterThan(1), "the head has several pieces");
            var allowed = Enumerable.Range(0, pieces).Select(i => i % 2 == 0).ToArray();

            double diagonal = Bounds.Diagonal(positions);
            var lo = positions.Aggregate(Vec3.Min);
            var random = new Random(9);
            int filtered = 0, mismatches = 0, hinted = 0, hintMismatches = 0;
            int sliverStart = m - 6;
            for (int q = 0; q < 6000; q++)
            {
                // The last third of the queries right beside a sliver, where it is often the nearest.
                if (q >= 4000)
                {
                    int t = sliverStart + q % 6;
                    var mid = (positions[triangles[3 * t]] + positions[triangles[3 * t + 1]]) * 0.5;
                    var near = mid + 1e-4 * diagonal * random.NextDouble() * RandomDirection.Next(random);
                    var hitNear = tree.Closest(near, Vec3.Zero);
                    double bestNear = double.PositiveInfinity;
                    for (int u = 0; u < m; u++)
                    {
                        var c = ClosestPointOnTriangle.Find(near, positions[triangles[3 * u]], positions[triangles[3 * u + 1]], positions[triangles[3 * u + 2]], out _, out _, out _);
                        double dn = (c - near).Length;
                        if (dn < bestNear) bestNear = dn; // a degenerate triangle gives NaN
                    }
                    if (!(Math.Abs(hitNear.Distance - bestNear) <= 1e-12 * diagonal)) mismatches++;
                    continue;
                }
                // Half the queries near the surface (a vertex moved a little), half anywhere in the box.
                var query = q % 2 == 0
                    ? positions[random.Next(positions.Length)] + 0.02 * diagonal * RandomDirection.Next(random)
                    : lo + diagonal * new Vec3(random.NextDouble(), random.NextDouble(), random.NextDouble()) * 0.6;
                var normal = q % 5 == 0 ? Vec3.Zero : RandomDirection.Next(random) * (q % 7 == 0 ? 1e-3 : 1);
                double maxDistance = q % 3 == 0 ? 0.05 * diagonal : double.PositiveInfinity;
                bool byPiece = q % 4 == 0;
                var hit = tree.Closest(query, normal, maxDistance, byPiece ? trianglePiece : null, byPiece ? allowed : null);

                double best = maxDistance;
                int bestTriangle = -1;
                for (int t = 0; t < m; t++)
                {
                    if (normal.LengthSquared > 0 && !(Vec3.Dot(tree.Normal(t), normal) > 0)) continue;
                    if (byPiece && !allowed[trianglePiece[t]]) continue;
                    var c = ClosestPointOnTriangle.Find(query, positions[triangles[3 * t]], positions[triangles[3 * t + 1]], positions[triangles[3 * t + 2]], out _, out _, out _);
                    double d = (c - query).Length;
                    if (d < best) { best = d; bestTriangle = t; }
                }
                if (normal.LengthSquared > 0) filtered++;
                bool same = hit.Found == (bestTriangle >= 0) && (!hit.Found || Math.Abs(hit.Distance - best) <= 1e-12 * diagonal);
                if (!same) mismatches++;
                if (!byPiece && double.IsPositiveInfinity(maxDistance))
                {
                    int hint = q % 3 == 1 ? tree.Closest(query + 0.01 * diagonal * RandomDirection.Next(random), normal).Triangle : random.Next(-1, m);
                    var started = tree.Closest(query, normal, hint);
                    hinted++;
                    if (!(started.Found == (bestTriangle >= 0) && (!started.Found || Math.Abs(started.Distance - best) <= 1e-12 * diagonal))) hintMismatches++;
                }
            }
            TestContext.WriteLine($"6000 queries (2000 beside a sliver) ({filtered} with a normal), {mismatches} differ from the search of every triangle; " +
                                  $"{hinted} started from a hint, {hintMismatches} differ");
            Assert.That(hinted, Is.GreaterThan(1000));
            Assert.That(mismatches, Is.Zero);
            Assert.That(hintMismatches, Is.Zero);
        }

        [Test]
        public void AnyWithinAgreesWithTheClosestPointsDistance()
        {
            var head = Procedural.SourceNeutral();
            var tree = new TriangleTree(head.Positions, head.Triangles);
            double diagonal = Bounds.Diagonal(head.Positions);
            var lo = head.Positions.Aggregate(Vec3.Min);
            var random = new Random(10);
            int within = 0, outside = 0, mismatches = 0;
            for (int q = 0; q < 4000; q++)
            {
                var query = lo + diagonal * new Vec3(random.NextDouble(), random.NextDouble(), random.NextDouble()) * 0.6;
                double radius = diagonal * Math.Pow(10, -3 + 3 * random.NextDouble());
                bool expected = tree.Closest(query, Vec3.Zero, radius).Found;
                if (tree.AnyWithin(query, radius) != expected) mismatches++;
                if (expected) within++; else outside++;
            }
            TestContext.WriteLine($"{within} queries with a triangle within the radius, {outside} without, {mismatches} differ");
            Assert.That(within, Is.GreaterThan(500));
            Assert.That(outside, Is.GreaterThan(500));
            Assert.That(mismatches, Is.Zero);
        }

        /// <summary>
        /// A query started from a bound just above some triangle's distance (as closure's check
        /// starts from a neighbour's or the neutral's closest triangle) returns the very triangle
        /// and point of one started at the radius: with the queries at vertices and edge midpoints,
        /// where several triangles are exactly as near and the first visited is the one returned,
        /// and with the bound from the nearest triangle itself (the tightest bound there is).
        /// </summary>
        [Test]
        public void ABoundFromANearTriangleChangesNoQuerysAnswer()
        {
            var head = Procedural.SourceNeutral();
            var positions = head.Positions;
            var triangles = head.Triangles;
            int m = triangles.Length / 3;
            var tree = new TriangleTree(positions, triangles);
            double diagonal = Bounds.Diagonal(positions);
            var random = new Random(3);
            int bounded = 0, ties = 0, differ = 0;
            for (int q = 0; q < 3000; q++)
            {
                int t = random.Next(m);
                var a = positions[triangles[3 * t]];
                var b = positions[triangles[3 * t + 1]];
                var query = q % 3 == 0 ? a : q % 3 == 1 ? 0.5 * (a + b) : a + 0.01 * diagonal * RandomDirection.Next(random);
                double radius = q % 2 == 0 ? double.PositiveInfinity : 0.03 * diagonal;
                var plain = tree.Closest(query, Vec3.Zero, radius);
                // Bounds from the answer itself, from a triangle sharing its corner, and from any triangle.
                foreach (int from in new[] { plain.Found ? plain.Triangle : t, t, random.Next(m) })
                {
                    double bound = Math.Min(radius, TriangleTree.BoundAbove(tree.DistanceTo(from, query)));
                    if (bound < radius) bounded++;
                    var started = tree.Closest(query, Vec3.Zero, bound);
                    bool same = started.Found == plain.Found && (!plain.Found || started.Triangle == plain.Triangle
                        && started.Point.X == plain.Point.X && started.Point.Y == plain.Point.Y && started.Point.Z == plain.Point.Z);
                    if (!same) differ++;
                }
                if (plain.Found)
                    for (int u = 0; u < m; u++)
                        if (u != plain.Triangle && tree.DistanceTo(u, query) == plain.Distance) { ties++; break; }
            }
            TestContext.WriteLine($"3000 queries, {bounded} bounded searches, {ties} queries with another triangle exactly as near, {differ} answers changed");
            Assert.That(ties, Is.GreaterThan(500), "the queries at vertices and edges have exact ties");
            Assert.That(bounded, Is.GreaterThan(3000));
            Assert.That(differ, Is.Zero);
        }
    }
}
