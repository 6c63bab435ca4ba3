using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// A 12 × 12 grid in which one vertex is moved until one interior triangle is a sliver whose
    /// smallest angle has sine s (issue 7, "Hardening"). The sliver stays manifold and part of the
    /// grid: its apex sits just off the diagonal of its quad, on the side it came from.
    /// </summary>
    static class SliverGrid
    {
        public const int N = 12;
        /// <summary>The smallest-angle sines the issue asks for.</summary>
        public static readonly double[] Sines = { 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8 };
        /// <summary>At most this fraction of the largest displacement, outside the sliver's 1-ring.</summary>
        public const double Allowed = 0.02;

        public static int Id(int i, int j) => j * (N + 1) + i;

        /// <summary>The unit grid in z = 0, each quad (i, j) split along its diagonal (i, j)–(i+1, j+1).</summary>
        public static (Vec3[] positions, int[] triangles) Grid()
        {
            var p = new List<Vec3>();
            for (int j = 0; j <= N; j++)
                for (int i = 0; i <= N; i++)
                    p.Add(new Vec3((double)i / N, (double)j / N, 0));
            var t = new List<int>();
            for (int j = 0; j < N; j++)
                for (int i = 0; i < N; i++)
                {
                    int a = Id(i, j);
                    t.AddRange(new[] { a, a + 1, a + N + 2 });
                    t.AddRange(new[] { a, a + N + 2, a + N + 1 });
                }
            return (p.ToArray(), t.ToArray());
        }

        /// <summary>Makes triangle ((i, j), (i+1, j), (i+1, j+1)) a sliver with smallest-angle sine
        /// <paramref name="sine"/>: its apex (i+1, j) moves to just beside the midpoint of the
        /// opposite side, on the side it came from, so every triangle keeps its orientation.</summary>
        public static Vec3[] Sliver(Vec3[] p, int i, int j, double sine)
        {
            var q = (Vec3[])p.Clone();
            Vec3 a = p[Id(i, j)], c = p[Id(i + 1, j + 1)];
            double half = 0.5 * (c - a).Length;
            // The angle at a (and at c) is the smallest: tan θ = height / half.
            double height = half * sine / Math.Sqrt(1 - sine * sine);
            q[Id(i + 1, j)] = 0.5 * (a + c) + height * new Vec3(1, -1, 0).Normalized();
            return q;
        }

        /// <summary>The sliver's vertices and every vertex that shares a triangle with them.</summary>
        public static bool[] OneRing(int[] triangles, int vertexCount, params int[] sliver)
        {
            var ring = new bool[vertexCount];
            for (int t = 0; t < triangles.Length / 3; t++)
                if (Enumerable.Range(0, 3).Any(k => sliver.Contains(triangles[3 * t + k])))
                    for (int k = 0; k < 3; k++) ring[triangles[3 * t + k]] = true;
            return ring;
        }

        /// <summary>A smooth expression that leaves the grid's border still (so it is pinned): a
        /// raised, slightly sheared patch of radius 0.4 around the centre.</summary>
        public static Vec3[] Patch(Vec3[] p) => p.Select(v =>
        {
            double r2 = (v - new Vec3(0.5, 0.5, 0)).LengthSquared / 0.16;
            return r2 < 1 ? v + Math.Pow(1 - r2, 3) * new Vec3(0.02, 0.05, 0.2) : v;
        }).ToArray();

        /// <summary>A smooth expression that moves every vertex (nothing to pin: one anchor holds the grid).</summary>
        public static Vec3[] Everywhere(Vec3[] p) => p.Select(v => v + new Vec3(
            0.05 * Math.Sin(3 * v.Y), 0.03 * v.X * v.X, 0.2 * Math.Exp(-(v - new Vec3(0.5, 0.5, 0)).LengthSquared / 0.25))).ToArray();

        /// <summary>Largest deviation outside <paramref name="ring"/> as a fraction of the reference's largest displacement.</summary>
        public static double DeviationOutside(Vec3[] actual, Vec3[] reference, Vec3[] referenceNeutral, bool[] ring)
        {
            double largest = 0, deviation = 0;
            for (int v = 0; v < actual.Length; v++)
            {
                largest = Math.Max(largest, (reference[v] - referenceNeutral[v]).Length);
                if (!ring[v]) deviation = Math.Max(deviation, (actual[v] - reference[v]).Length);
            }
            return deviation / largest;
        }

        public static Vec3[] TransferOne(Vec3[] source, Vec3[] shape, Vec3[] target, int[] triangles, TransferOptions options = null) =>
            DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source,
                SourceTriangles = triangles,
                SourceShapes = new[] { shape },
                TargetNeutral = target,
                TargetTriangles = triangles,
            }, options).Shapes[0];
    }
}
