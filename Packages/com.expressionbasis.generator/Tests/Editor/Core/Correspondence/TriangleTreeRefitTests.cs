using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// <see cref="TriangleTree.Refit"/>: a tree built on a neutral and refitted to a shape answers
    /// every closest-point query as a tree built on the shape does (the same distance, a point on
    /// the same surface), with and without the normal filter, on a shape that moves part of the
    /// mesh far (so the refitted boxes overlap), folds it and leaves slivers.
    /// </summary>
    public class TriangleTreeRefitTests
    {
        [Test]
        public void ARefittedTreeFindsWhatABuiltTreeFinds()
        {
            const int N = 30;
            var rng = new Random(11);
            var neutral = new List<Vec3>();
            for (int j = 0; j <= N; j++)
                for (int i = 0; i <= N; i++)
                    neutral.Add(new Vec3(i + 0.3 * rng.NextDouble(), j + 0.3 * rng.NextDouble(), 0.2 * rng.NextDouble()));
            var tri = new List<int>();
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++)
                {
                    int a = j * (N + 1) + i;
                    tri.AddRange(new[] { a, a + 1, a + N + 2, a, a + N + 2, a + N + 1 });
                }
            var p = neutral.ToArray();
            var shape = new Vec3[p.Length];
            for (int v = 0; v < p.Length; v++)
            {
                var q = p[v];
                // A fold over x = 15, a far move of one corner, and a column squeezed to slivers.
                double x = q.X > 15 ? 15 - 0.3 * (q.X - 15) : q.X;
                double z = q.X > 15 ? q.Z + 0.5 * (q.X - 15) : q.Z;
                var r = new Vec3(x, q.Y, z);
                if (q.X < 5 && q.Y < 5) r += new Vec3(20, 20, 8);
                if (Math.Abs(q.X - 10) < 0.5) r = new Vec3(10, r.Y, r.Z);
                shape[v] = r;
            }
            var triangles = tri.ToArray();
            var refitted = new TriangleTree(p, triangles).Refit(shape);
            var built = new TriangleTree(shape, triangles);
            for (int k = 0; k < 400; k++)
            {
                var query = new Vec3(40 * rng.NextDouble() - 5, 40 * rng.NextDouble() - 5, 16 * rng.NextDouble() - 4);
                var normal = k % 2 == 0 ? Vec3.Zero : new Vec3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5);
                double limit = k % 3 == 0 ? 3 : double.PositiveInfinity;
                var a = refitted.Closest(query, normal, limit);
                var b = built.Closest(query, normal, limit);
                Assert.That(a.Found, Is.EqualTo(b.Found), $"query {k}");
                if (!a.Found) continue;
                Assert.That(a.Distance, Is.EqualTo(b.Distance).Within(1e-12 * (1 + b.Distance)), $"query {k}");
                Assert.That((a.Point - query).Length, Is.EqualTo(a.Distance).Within(1e-12 * (1 + a.Distance)));
                if (normal.LengthSquared > 0)
                    Assert.That(Vec3.Dot(refitted.Normal(a.Triangle), normal), Is.GreaterThan(0), "the normal filter holds");
            }
            var (min, max) = refitted.Bounds;
            foreach (var q in shape)
                Assert.That(q.X >= min.X && q.Y >= min.Y && q.Z >= min.Z && q.X <= max.X && q.Y <= max.Y && q.Z <= max.Z, "the root box holds the shape");
        }
    }
}
