using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;
using NUnit.Framework;

namespace ExpressionBasis.Tests
{
    public static class MeshAssert
    {
        /// <summary>Largest distance between corresponding points.</summary>
        public static double MaxDistance(IReadOnlyList<Vec3> a, IReadOnlyList<Vec3> b)
        {
            Assert.That(a.Count, Is.EqualTo(b.Count), "vertex counts");
            double max = 0;
            for (int i = 0; i < a.Count; i++)
            {
                double d = (a[i] - b[i]).Length;
                if (double.IsNaN(d)) return double.NaN;
                max = Math.Max(max, d);
            }
            return max;
        }

        public static void AllFinite(IReadOnlyList<Vec3> points, string what)
        {
            for (int i = 0; i < points.Count; i++)
                Assert.That(points[i].IsFinite, Is.True, $"{what}: vertex {i} is {points[i]}");
        }

        /// <summary>Asserts each point matches within <paramref name="relative"/> × the diagonal of <paramref name="expected"/>.</summary>
        public static void Close(IReadOnlyList<Vec3> actual, IReadOnlyList<Vec3> expected, double relative, string what)
        {
            double tolerance = relative * Bounds.Diagonal(expected);
            double max = MaxDistance(actual, expected);
            Assert.That(max, Is.LessThanOrEqualTo(tolerance), $"{what}: max deviation {max:G3} (tolerance {tolerance:G3})");
        }
    }
}
