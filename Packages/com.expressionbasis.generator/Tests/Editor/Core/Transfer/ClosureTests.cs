using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Closure (issue 8) on a synthetic "eye" that always runs: a flat sheet with a lens-shaped
    /// opening whose rims (the lids) a source shape brings together (97% of the gap closed at the
    /// middle). The target has other proportions (25% wider), an opening 60% taller (the rims
    /// moved apart, the lid material itself unchanged) and another tessellation (midpoint
    /// subdivision, 4× the triangles). Gradients alone move the target's rims as far as the
    /// source's, which closes the taller opening only partly; closure must close it as far as the
    /// template does.
    /// </summary>
    public class ClosureTests
    {
        const int N = 40;              // cells per side of the sheet [−1, 1]²
        const double HalfHeight = 0.3; // the opening's half height at x = 0
        const double HalfWidth = 0.7;
        const double Band = 0.65;      // how far from the rim the shape's motion reaches
        const double TemplateClosure = 0.97;

        sealed class Sheet
        {
            public Vec3[] Neutral;
            public int[] Triangles;
            public double[] Rim;   // per vertex: its column's rim height (0: no opening there)
            public int Upper, Lower; // the rim vertices at x = 0
        }

        static Sheet MakeSheet()
        {
            var p = new List<Vec3>();
            for (int j = 0; j <= N; j++)
                for (int i = 0; i <= N; i++)
                    p.Add(new Vec3(-1 + 2.0 * i / N, -1 + 2.0 * j / N, 0));
            double Opening(double x) => Math.Abs(x) < HalfWidth ? HalfHeight * (1 - x * x / (HalfWidth * HalfWidth)) : 0;
            var tri = new List<int>();
            var used = new bool[p.Count];
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++)
                {
                    int a = j * (N + 1) + i;
                    var c = 0.25 * (p[a] + p[a + 1] + p[a + N + 1] + p[a + N + 2]);
                    if (Math.Abs(c.Y) < Opening(c.X)) continue; // the opening
                    tri.AddRange(new[] { a, a + 1, a + N + 2, a, a + N + 2, a + N + 1 });
                    foreach (int v in new[] { a, a + 1, a + N + 1, a + N + 2 }) used[v] = true;
                }
            var rim = new double[p.Count];
            for (int i = 0; i <= N; i++)
            {
                double m = double.MaxValue;
                for (int j = 0; j <= N; j++)
                {
                    int v = j * (N + 1) + i;
                    if (used[v]) m = Math.Min(m, Math.Abs(p[v].Y));
                }
                for (int j = 0; j <= N; j++) rim[j * (N + 1) + i] = m < 1e-9 ? 0 : m;
            }
            int mid = N / 2;
            int upper = -1, lower = -1;
            for (int j = 0; j <= N; j++)
            {
                int v = j * (N + 1) + mid;
                if (!used[v]) continue;
                if (Math.Abs(Math.Abs(p[v].Y) - rim[v]) < 1e-9) { if (p[v].Y > 0) upper = v; else lower = v; }
            }
            return new Sheet { Neutral = p.ToArray(), Triangles = tri.ToArray(), Rim = rim, Upper = upper, Lower = lower };
        }

        /// <summary>The blink: each rim moves towards the middle line by 97% of its height, the
        /// motion fading smoothly over <see cref="Band"/>.</summary>
        static Vec3[] Blink(Sheet s) => s.Neutral.Select((q, v) =>
        {
            double m = s.Rim[v], d = Math.Abs(q.Y) - m;
            if (m <= 0 || d < -1e-9 || d >= Band) return q;
            double t = Math.Max(0, d) / Band;
            return q - new Vec3(0, Math.Sign(q.Y) * TemplateClosure * m * (1 - t) * (1 - t), 0);
        }).ToArray();

        /// <summary>The target's shape: 25% wider, the rims moved apart by 60% of their height
        /// (a band of 0.15 translated, fading to nothing by 0.5 from the rim).</summary>
        static Vec3 Open(Sheet s, int v)
        {
            var q = s.Neutral[v];
            double m = s.Rim[v], d = Math.Abs(q.Y) - m;
            double y = q.Y;
            if (m > 0 && d > -1e-9 && d < 0.5)
            {
                double f = d <= 0.15 ? 1 : 1 - (d - 0.15) / 0.35;
                y += Math.Sign(q.Y) * 0.6 * m * f;
            }
            return new Vec3(1.25 * q.X, y, q.Z);
        }

        static double Closure(Vec3[] neutral, Vec3[] shape, int a, int b) =>
            1 - (shape[a] - shape[b]).Length / (neutral[a] - neutral[b]).Length;

        static (double template, double target, TransferResult result) Transfer(bool closure) => Transfer(closure, 0);

        static (double template, double target, TransferResult result) Transfer(bool closure, int threads)
        {
            var s = MakeSheet();
            var blink = Blink(s);
            var fitted = Enumerable.Range(0, s.Neutral.Length).Select(v => Open(s, v)).ToArray();
            var sub = new MidpointSubdivision(s.Neutral.Length, s.Triangles);
            var target = sub.Apply(fitted);
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = s.Neutral, SourceTriangles = s.Triangles, SourceShapes = new[] { blink },
                TargetNeutral = target, TargetTriangles = sub.Triangles,
                Map = sub.Map(s.Triangles.Length / 3), Vertices = sub.Vertices(), DeformedSource = fitted,
            }, new TransferOptions { Closure = closure ? new ClosureOptions() : null, Threads = threads });
            // Subdivision keeps the original vertices' indices: the rims' middle is the same pair.
            double template = Closure(s.Neutral, blink, s.Upper, s.Lower);
            double onTarget = Closure(target, result.Shapes[0], s.Upper, s.Lower);
            TestContext.WriteLine($"closure {closure}: gap closed {100 * template:F1}% on the template, {100 * onTarget:F1}% on the target " +
                                  $"(gap {(target[s.Upper] - target[s.Lower]).Length:F3} → {(result.Shapes[0][s.Upper] - result.Shapes[0][s.Lower]).Length:F4})");
            return (template, onTarget, result);
        }

        /// <summary>One thread or several, the same bits: the contact search beside the setup or
        /// after it, and the one constrained shape's Gram rows shared out among the threads
        /// (a shape that is more than a thread's share of that work) or computed by one.</summary>
        [Test]
        public void ThreadsChangeNoBitOfTheOutput()
        {
            var one = Transfer(true, 1).result;
            Assume.That(one.Closure.ConstraintCounts[0], Is.GreaterThan(8), "the blink is constrained");
            foreach (int threads in new[] { 2, 3 })
            {
                var many = Transfer(true, threads).result;
                int differ = 0;
                for (int v = 0; v < one.Shapes[0].Length; v++)
                {
                    Vec3 a = one.Shapes[0][v], b = many.Shapes[0][v];
                    if (BitConverter.DoubleToInt64Bits(a.X) != BitConverter.DoubleToInt64Bits(b.X) || BitConverter.DoubleToInt64Bits(a.Y) != BitConverter.DoubleToInt64Bits(b.Y)
                        || BitConverter.DoubleToInt64Bits(a.Z) != BitConverter.DoubleToInt64Bits(b.Z)) differ++;
                }
                Assert.That(differ, Is.Zero, $"{threads} threads against one");
            }
        }

        [Test]
        public void WithoutClosureTheTallerOpeningClosesOnlyPartly()
        {
            var (template, target, result) = Transfer(closure: false);
            Assert.That(result.Closure, Is.Null);
            Assert.That(template, Is.EqualTo(TemplateClosure).Within(1e-9));
            Assert.That(target, Is.LessThan(0.95 * template), "the case needs closure: gradients alone close it");
        }

        [Test]
        public void ClosureClosesTheLidsOfATargetOfOtherProportionsAndTessellation()
        {
            var (template, target, result) = Transfer(closure: true);
            Assert.That(result.Closure, Is.Not.Null);
            var pairs = result.Closure.Pairs[0];
            TestContext.WriteLine($"{pairs.Count} contact pairs, {result.Closure.ConstraintCounts[0]} constraints, " +
                                  $"plan {result.Closure.PlanSeconds:F3} s, solve {result.Closure.SolveSeconds:F3} s");
            Assert.That(pairs.Count, Is.GreaterThan(10), "the rims meet along the opening");
            Assert.That(result.Closure.ConstraintCounts[0], Is.EqualTo(pairs.Count));
            Assert.That(target, Is.GreaterThanOrEqualTo(0.95 * template));
            Assert.That(target, Is.LessThanOrEqualTo(1.0), "the rims meet; they do not pass through each other");
            MeshAssert.AllFinite(result.Shapes[0], "blink");
        }

        [Test]
        public void TheRimsDoNotCrossAnywhere()
        {
            // Every pair's offset keeps the template's direction: upper stays above lower.
            var (_, _, result) = Transfer(closure: true);
            var s = MakeSheet();
            foreach (var p in result.Closure.Pairs[0])
            {
                int up = s.Neutral[p.A].Y > 0 ? p.A : p.B, low = up == p.A ? p.B : p.A;
                Assert.That(result.Shapes[0][up].Y, Is.GreaterThan(result.Shapes[0][low].Y), $"pair {p.A}-{p.B}");
            }
        }

        /// <summary>A UV sphere (another piece) appended to a mesh: its positions and triangles.</summary>
        static void AddBall(List<Vec3> p, List<int> tri, Vec3 centre, double radius)
        {
            const int rings = 10, segments = 16;
            int first = p.Count;
            p.Add(centre + new Vec3(0, 0, radius)); // front pole
            for (int r = 1; r < rings; r++)
                for (int k = 0; k < segments; k++)
                {
                    double theta = Math.PI * r / rings, phi = 2 * Math.PI * k / segments;
                    p.Add(centre + radius * new Vec3(Math.Sin(theta) * Math.Cos(phi), Math.Sin(theta) * Math.Sin(phi), Math.Cos(theta)));
                }
            int back = p.Count;
            p.Add(centre + new Vec3(0, 0, -radius));
            int At(int r, int k) => first + 1 + (r - 1) * segments + (k % segments);
            for (int k = 0; k < segments; k++)
            {
                tri.AddRange(new[] { first, At(1, k), At(1, k + 1) });
                for (int r = 1; r < rings - 1; r++)
                    tri.AddRange(new[] { At(r, k), At(r + 1, k), At(r + 1, k + 1), At(r, k), At(r + 1, k + 1), At(r, k + 1) });
                tri.AddRange(new[] { At(rings - 1, k), back, At(rings - 1, k + 1) });
            }
        }

        [Test]
        public void ALidClosingOverAnEyeballFurtherForwardIsPushedBackInFrontOfIt()
        {
            // The sheet with a ball behind the opening (its front 0.05 behind the rims, so the
            // template's blink passes in front of it); on the target the ball sits forward, 0.15
            // out of the opening, and the closed rims go through it.
            var s = MakeSheet();
            var blink = Blink(s);
            int n = s.Neutral.Length;
            var p = s.Neutral.ToList();
            var tri = s.Triangles.ToList();
            AddBall(p, tri, new Vec3(0, 0, -0.3), 0.25);
            var source = p.ToArray();
            var shape = blink.Concat(source.Skip(n)).ToArray();
            var fitted = Enumerable.Range(0, n).Select(v => Open(s, v)).Concat(source.Skip(n).Select(q => q + new Vec3(0, 0, 0.2))).ToArray();
            var sub = new MidpointSubdivision(source.Length, tri.ToArray());
            var target = sub.Apply(fitted);
            TransferResult Run(bool closure) => DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source, SourceTriangles = tri.ToArray(), SourceShapes = new[] { shape }, ShapeNames = new[] { "blink" },
                TargetNeutral = target, TargetTriangles = sub.Triangles,
                Map = sub.Map(tri.Count / 3), Vertices = sub.Vertices(), DeformedSource = fitted,
            }, new TransferOptions { Closure = closure ? new ClosureOptions() : null });
            var result = Run(true);
            foreach (var w in result.Warnings) TestContext.WriteLine(w);
            TestContext.WriteLine($"pass through: target {result.Closure.PassThroughTarget[0]}, template {result.Closure.PassThroughTemplate[0]}, pushed out {result.Closure.PassThroughPushed[0]}, left {result.Closure.PassThroughLeft[0]}; check {result.Closure.CheckSeconds:F3} s");
            Assert.That(Closure(target, result.Shapes[0], s.Upper, s.Lower), Is.GreaterThanOrEqualTo(0.95 * TemplateClosure), "closure still closes");
            Assert.That(result.Closure.PassThroughTemplate[0], Is.EqualTo(0));
            Assert.That(result.Closure.PassThroughTarget[0], Is.GreaterThan(0));
            Assert.That(result.Closure.PassThroughPushed[0], Is.EqualTo(result.Closure.PassThroughTarget[0]));
            Assert.That(result.Closure.PassThroughLeft[0], Is.EqualTo(0));
            Assert.That(result.Warnings, Has.None.Contains("pass through"));
            // Checked independently on the output: no sheet vertex is behind the ball's surface.
            var piece = MeshAdjacency.Pieces(target.Length, sub.Triangles, null, out int pieces);
            var flags = new PassThrough(target, sub.Triangles, piece, pieces).Flags(result.Shapes[0], 1e-4 * Bounds.Diagonal(target), strict: true);
            Assert.That(flags == null || !flags.Any(f => f), "nothing passes through the ball");
            // Without the push (the solve alone), it does: the case is the hard one.
            Assert.That(result.Closure.PassThroughTarget[0], Is.GreaterThan(5));
            // With the ball where the template has it, nothing passes through.
            var control = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source, SourceTriangles = tri.ToArray(), SourceShapes = new[] { shape }, ShapeNames = new[] { "blink" },
                TargetNeutral = sub.Apply(source), TargetTriangles = sub.Triangles, Map = sub.Map(tri.Count / 3), Vertices = sub.Vertices(),
            });
            Assert.That(control.Closure.PassThroughTarget[0], Is.EqualTo(0));
            Assert.That(control.Warnings, Has.None.Contains("pass through"));
            // The sheet of the other tests has no second part: nothing to warn about.
            Assert.That(Transfer(closure: true).result.Warnings, Has.None.Contains("pass through"));
        }

        [Test]
        public void ASheetWithoutContactGetsNoPairs()
        {
            // A shape that moves the rims by 30% only: they stay apart, nothing is constrained.
            var s = MakeSheet();
            var blink = Blink(s);
            var half = s.Neutral.Select((q, v) => q + 0.3 / TemplateClosure * (blink[v] - q)).ToArray();
            var pairs = ContactPairs.Find(s.Neutral, half, s.Triangles, new ClosureOptions(), Bounds.Diagonal(s.Neutral));
            Assert.That(pairs, Is.Empty);
        }
    }
}
