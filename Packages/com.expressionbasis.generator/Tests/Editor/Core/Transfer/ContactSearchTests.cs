using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// The contact search's pruning (motion bounds, buckets whose displacements differ too little,
    /// cells beyond a start's reach, the A* path test) must not change its result: on a hostile
    /// sheet — jittered vertices, an opening whose rims a shape closes, a region squeezed within
    /// one surface, a region moved rigidly, a second piece lying just over the first, a fold whose
    /// two sheets are pinched together from a gap near the smallest that counts — the pairs
    /// equal those of the rule applied to every pair of vertices, with a plain Dijkstra for the
    /// path test.
    /// </summary>
    public class ContactSearchTests
    {
        const int N = 36;

        /// <summary>The opening's half height at x: a lens from x = −0.8 to 0.2.</summary>
        static double Opening(double x) => Math.Abs(x + 0.3) < 0.5 ? 0.25 * (1 - (x + 0.3) * (x + 0.3) / 0.25) : 0;

        static (Vec3[] p, int[] tri) MakeMesh()
        {
            var rng = new Random(7);
            var p = new List<Vec3>();
            double h = 2.0 / N;
            for (int j = 0; j <= N; j++)
                for (int i = 0; i <= N; i++)
                    p.Add(new Vec3(-1 + i * h + 0.3 * h * (rng.NextDouble() - 0.5), -1 + j * h + 0.3 * h * (rng.NextDouble() - 0.5), 0.05 * h * rng.NextDouble()));
            var tri = new List<int>();
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++)
                {
                    int a = j * (N + 1) + i;
                    var c = 0.25 * (p[a] + p[a + 1] + p[a + N + 1] + p[a + N + 2]);
                    if (Math.Abs(c.Y) < Opening(c.X)) continue;
                    tri.AddRange(new[] { a, a + 1, a + N + 2, a, a + N + 2, a + N + 1 });
                }
            // A second piece, a small sheet 0.4 h over the first (a layer, like lashes over a lid).
            int offset = p.Count;
            const int M = 8;
            for (int j = 0; j <= M; j++)
                for (int i = 0; i <= M; i++)
                    p.Add(new Vec3(0.3 + i * h, 0.3 + j * h, 0.4 * h));
            for (int j = 0; j < M; j++)
                for (int i = 0; i < M; i++)
                {
                    int a = offset + j * (M + 1) + i;
                    tri.AddRange(new[] { a, a + 1, a + M + 2, a, a + M + 2, a + M + 1 });
                }
            // A fold: two sheets 0.015 apart (under 2× MinNeutralGap × diagonal), joined along
            // x = 0.3 — one piece, two surfaces, as lips are. `pinch` brings them to a tenth of
            // that: pairs near the bounds the pruning uses.
            int lower = p.Count;
            for (int j = 0; j <= M; j++)
                for (int i = 0; i <= M; i++)
                    p.Add(new Vec3(0.3 + i * h, -0.9 + j * h, 1));
            int upper = p.Count;
            for (int j = 0; j <= M; j++)
                for (int i = 0; i <= M; i++)
                    p.Add(new Vec3(0.3 + i * h, -0.9 + j * h, 1 + FoldGap));
            foreach (int o in new[] { lower, upper })
                for (int j = 0; j < M; j++)
                    for (int i = 0; i < M; i++)
                    {
                        int a = o + j * (M + 1) + i;
                        tri.AddRange(new[] { a, a + 1, a + M + 2, a, a + M + 2, a + M + 1 });
                    }
            for (int j = 0; j < M; j++)
            {
                int a = lower + j * (M + 1), b = upper + j * (M + 1);
                tri.AddRange(new[] { a, b, b + M + 1, a, b + M + 1, a + M + 1 });
            }
            return (p.ToArray(), tri.ToArray());
        }

        const double FoldGap = 0.015;

        static Vec3[][] Shapes(Vec3[] p)
        {
            var blink = p.Select(q =>
            {
                // Each rim moves to 3% of its height over the middle line, the motion falling off
                // over 0.4 away from the rim.
                double o = Opening(q.X), away = Math.Abs(q.Y) - o;
                if (o <= 0 || away < -1e-9) return q;
                double move = 0.97 * o * Math.Max(0, 1 - away / 0.4);
                return new Vec3(q.X, q.Y - Math.Sign(q.Y) * move, q.Z);
            }).ToArray();
            var squeeze = p.Select(q =>
            {
                // Within one surface: x squeezed towards 0.5 around it (one surface compressed).
                double fall = Math.Max(0, 1 - Math.Abs(q.X - 0.5) / 0.3) * Math.Max(0, 1 - Math.Abs(q.Y + 0.6) / 0.3);
                return new Vec3(0.5 + (q.X - 0.5) * (1 - 0.9 * fall), q.Y, q.Z);
            }).ToArray();
            var rigid = p.Select(q => q.X > 0.2 ? q + new Vec3(0.01, -0.3, 0.02) : q).ToArray();
            var rng = new Random(3);
            var wobble = p.Select(q => q + 0.02 * new Vec3(Math.Sin(5 * q.X + 1), Math.Cos(4 * q.Y), Math.Sin(3 * q.X * q.Y)) + 1e-3 * new Vec3(rng.NextDouble(), rng.NextDouble(), rng.NextDouble())).ToArray();
            var pinch = p.Select(q => q.Z > 1 + 0.5 * FoldGap ? new Vec3(q.X, q.Y, q.Z - 0.9 * FoldGap * Math.Min(1, (q.X - 0.3) / 0.1)) : q).ToArray();
            var both = blink.Select((q, v) => q + (rigid[v] - p[v]) + (squeeze[v] - p[v])).ToArray();
            return new[] { blink, squeeze, rigid, wobble, both, pinch };
        }

        /// <summary>The rule of <see cref="ContactPairs"/> over every pair of vertices.</summary>
        static List<ContactPair> Reference(Vec3[] neutral, Vec3[] shape, int[] tri, ClosureOptions o, double diagonal, bool[] only)
        {
            int n = neutral.Length;
            var used = new bool[n];
            foreach (int t in tri) used[t] = true;
            var piece = MeshAdjacency.Pieces(n, tri, null, out _);
            double apart = o.MinNeutralGap * diagonal, touch = o.ContactTolerance * diagonal, moved = o.MovedTolerance * diagonal;
            var candidates = new List<ContactPair>();
            for (int a = 0; a < n; a++)
                for (int b = a + 1; b < n; b++)
                {
                    if (!used[a] || !used[b] || (only != null && (!only[a] || !only[b])) || piece[a] != piece[b]) continue;
                    if (Math.Max((shape[a] - neutral[a]).Length, (shape[b] - neutral[b]).Length) <= moved) continue;
                    double d0 = (neutral[a] - neutral[b]).Length, d1 = (shape[a] - shape[b]).Length;
                    if (d0 > apart && d1 <= touch && d1 <= o.MaxGapRatio * d0) candidates.Add(new ContactPair(a, b, d0, d1));
                }
            candidates.Sort((p, q) => (p.ShapeDistance / p.NeutralDistance).CompareTo(q.ShapeDistance / q.NeutralDistance));
            var neighbours = new List<int>[n];
            for (int v = 0; v < n; v++) neighbours[v] = new List<int>();
            for (int t = 0; t < tri.Length; t += 3)
                for (int k = 0; k < 3; k++)
                {
                    neighbours[tri[t + k]].Add(tri[t + (k + 1) % 3]);
                    neighbours[tri[t + (k + 1) % 3]].Add(tri[t + k]);
                }
            var taken = new bool[n];
            var result = new List<ContactPair>();
            foreach (var p in candidates)
            {
                if (taken[p.A] || taken[p.B]) continue;
                double limit = o.MinSurfaceRatio * Math.Min(p.NeutralDistance, o.SurfaceSearchCap * diagonal);
                if (ShortestPath(neutral, neighbours, p.A, p.B) < limit) continue;
                taken[p.A] = taken[p.B] = true;
                result.Add(p);
            }
            return result.OrderBy(p => p.A).ThenBy(p => p.B).ToList();
        }

        static double ShortestPath(Vec3[] p, List<int>[] neighbours, int a, int b)
        {
            var distance = new Dictionary<int, double> { [a] = 0 };
            var queue = new SortedSet<(double, int)> { (0, a) };
            while (queue.Count > 0)
            {
                var (d, v) = queue.Min;
                queue.Remove(queue.Min);
                if (v == b) return d;
                foreach (int w in neighbours[v])
                {
                    double dw = d + (p[v] - p[w]).Length;
                    if (distance.TryGetValue(w, out double old) && old <= dw) continue;
                    if (distance.ContainsKey(w)) queue.Remove((old, w));
                    distance[w] = dw;
                    queue.Add((dw, w));
                }
            }
            return double.PositiveInfinity;
        }

        [Test]
        public void TheSearchFindsExactlyThePairsOfTheRuleOverAllPairs()
        {
            var (p, tri) = MakeMesh();
            double diagonal = Bounds.Diagonal(p);
            var options = new ClosureOptions();
            // Only some vertices may be in a pair (closure passes the transferred ones).
            var only = p.Select(q => q.X < 0.8).ToArray();
            foreach (var restrict in new[] { null, only })
            {
                var search = new ContactSearch(p, tri, options, restrict);
                var worker = search.NewWorker();
                int total = 0, pinched = 0;
                foreach (var shape in Shapes(p))
                {
                    var expected = Reference(p, shape, tri, options, diagonal, restrict);
                    // One worker reused from shape to shape, as closure does.
                    var found = search.Find(shape, diagonal, worker);
                    Assert.That(found.Select(q => (q.A, q.B)), Is.EqualTo(expected.Select(q => (q.A, q.B))));
                    total += found.Count;
                    pinched = found.Count(q => p[q.A].Z >= 1 && Math.Abs(q.NeutralDistance - FoldGap) < 1e-9);
                }
                Assert.That(pinched, Is.GreaterThan(20), "the pinch brings the fold's sheets together");
                Assert.That(total, Is.GreaterThan(10), "the blink closes the rims: there are pairs to find");
            }
        }

        [Test]
        public void EdgeListsHoldEachNeighbourOnce()
        {
            // Two triangles sharing an edge, one degenerate (a repeated corner) and an unused vertex.
            var edges = new EdgeLists(5, new[] { 0, 1, 2, 2, 1, 3, 3, 3, 1 });
            int[] Of(int v) => edges.Neighbour.Skip(edges.Start[v]).Take(edges.Start[v + 1] - edges.Start[v]).ToArray();
            Assert.That(Of(0), Is.EqualTo(new[] { 1, 2 }));
            Assert.That(Of(1), Is.EqualTo(new[] { 0, 2, 3 }));
            Assert.That(Of(3), Is.EqualTo(new[] { 1, 2 }));
            Assert.That(Of(4), Is.Empty);
        }
    }
}
