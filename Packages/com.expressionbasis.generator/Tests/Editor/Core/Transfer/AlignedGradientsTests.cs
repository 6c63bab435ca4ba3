using System;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// SourceFrames.AlignedGradients writes R (Ṽ V⁻¹) Rᵀ out on scalars for speed; the outputs
    /// stay byte-identical only if it gives the operators' bits (Mat3, Vec3) for every triangle:
    /// ordinary, thin, collapsed in the expression, degenerate in the neutral, and left out.
    /// </summary>
    public class AlignedGradientsTests
    {
        [Test]
        public void TheWrittenOutProductGivesTheOperatorsBits()
        {
            var random = new Random(20261215);
            const int n = 600;
            var neutral = new Vec3[n];
            var shape = new Vec3[n];
            for (int i = 0; i < n; i++)
            {
                neutral[i] = new Vec3(Next(random), Next(random), Next(random));
                shape[i] = neutral[i] + 0.1 * new Vec3(Next(random), Next(random), Next(random));
            }
            // Collapsed in the expression (a point) and degenerate in the neutral (a repeated vertex).
            shape[3] = shape[4] = shape[5];
            neutral[7] = neutral[8];
            var triangles = new int[3 * 500];
            for (int t = 0; t < 500; t++)
            {
                triangles[3 * t] = random.Next(n);
                triangles[3 * t + 1] = random.Next(n);
                triangles[3 * t + 2] = random.Next(n);
            }
            int[] special = { 3, 4, 5, 7, 8, 9 };
            Array.Copy(special, 0, triangles, 0, special.Length);
            var frames = new SourceFrames(neutral, triangles, 3.0);
            Assert.That(frames.DegenerateCount, Is.GreaterThan(0), "a neutral-degenerate triangle is among them");
            var rotation = Rotation(0.7, new Vec3(1, -2, 0.5));
            var needed = new bool[500];
            for (int t = 0; t < needed.Length; t++) needed[t] = random.Next(4) != 0;
            var all = new Mat3[500];
            var some = new Mat3[500];
            frames.AlignedGradients(shape, rotation, all);
            frames.AlignedGradients(shape, rotation, some, needed);
            for (int t = 0; t < 500; t++)
            {
                var expected = frames.AlignedGradient(t, shape, rotation);
                AssertSameBits(all[t], expected, t);
                if (needed[t]) AssertSameBits(some[t], expected, t);
                else AssertSameBits(some[t], default, t); // left as it was
            }
        }

        static double Next(Random r) => (r.NextDouble() - 0.5) * Math.Pow(10, r.Next(-3, 4));

        static Mat3 Rotation(double angle, Vec3 axis)
        {
            var k = axis.Normalized();
            double c = Math.Cos(angle), s = Math.Sin(angle), C = 1 - c;
            return new Mat3(
                c + k.X * k.X * C, k.X * k.Y * C - k.Z * s, k.X * k.Z * C + k.Y * s,
                k.Y * k.X * C + k.Z * s, c + k.Y * k.Y * C, k.Y * k.Z * C - k.X * s,
                k.Z * k.X * C - k.Y * s, k.Z * k.Y * C + k.X * s, c + k.Z * k.Z * C);
        }

        static void AssertSameBits(Mat3 actual, Mat3 expected, int t)
        {
            double[] a = { actual.M00, actual.M01, actual.M02, actual.M10, actual.M11, actual.M12, actual.M20, actual.M21, actual.M22 };
            double[] e = { expected.M00, expected.M01, expected.M02, expected.M10, expected.M11, expected.M12, expected.M20, expected.M21, expected.M22 };
            for (int k = 0; k < 9; k++)
                Assert.That(BitConverter.DoubleToInt64Bits(a[k]), Is.EqualTo(BitConverter.DoubleToInt64Bits(e[k])), $"triangle {t}, entry {k}: {a[k]:R} vs {e[k]:R}");
        }
    }
}
