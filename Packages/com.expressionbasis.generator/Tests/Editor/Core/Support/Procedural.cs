using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Tests
{
    /// <summary>Procedural inputs for transfer tests.</summary>
    public static class Procedural
    {
        public static ObjMesh SourceNeutral() => SampleHead.Neutral(SampleHead.SourceProportions, "source_neutral");

        public static List<Vec3[]> SourceShapes() =>
            SampleHead.ExpressionNames.Select(e => SampleHead.Expression(SampleHead.SourceProportions, e, e).Positions).ToList();

        public static Vec3[] Map(IReadOnlyList<Vec3> p, Func<Vec3, Vec3> f) => p.Select(f).ToArray();

        public static TransferInput SameTopology(ObjMesh source, IReadOnlyList<Vec3[]> shapes, Vec3[] target) => new TransferInput
        {
            SourceNeutral = source.Positions,
            SourceTriangles = source.Triangles,
            SourceShapes = shapes,
            TargetNeutral = target,
            TargetTriangles = source.Triangles,
        };

        /// <summary>A regular grid of (n+1)² vertices in the plane z = 0, as quads.</summary>
        public static (List<Vec3> positions, List<int[]> faces) Grid(int n, Vec3 origin, double size)
        {
            var p = new List<Vec3>();
            var f = new List<int[]>();
            for (int j = 0; j <= n; j++)
                for (int i = 0; i <= n; i++)
                    p.Add(origin + new Vec3(size * i / n, size * j / n, 0));
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    int a = j * (n + 1) + i;
                    f.Add(new[] { a, a + 1, a + n + 2, a + n + 1 });
                }
            return (p, f);
        }

        /// <summary>A smooth bump over a patch, for expressions of grid meshes.</summary>
        public static Vec3[] Bump(IReadOnlyList<Vec3> p, Vec3 center, double radius, Vec3 amount, int from, int to)
        {
            var r = p.ToArray();
            for (int i = from; i < to; i++)
            {
                double d2 = (p[i] - center).LengthSquared / (radius * radius);
                r[i] = p[i] + Math.Exp(-d2) * amount;
            }
            return r;
        }
    }
}
