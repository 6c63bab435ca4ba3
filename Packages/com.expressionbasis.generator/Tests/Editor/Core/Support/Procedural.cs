using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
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

        /// <summary>The source head's proportions at another tessellation: 40 × 56 quads instead of
        /// 48 × 64, eyes 8 × 12 instead of 10 × 16.</summary>
        public static SampleHead.Proportions OtherTessellation => SampleHead.SourceProportions.WithResolution(40, 56, 8, 12);

        /// <summary>
        /// Markers between the sample head and <see cref="OtherTessellation"/> where both grids
        /// have a vertex: rings 6k ↔ 5k and segments 8j ↔ 7j (vertex 1 + (ring − 1) · segments +
        /// segment), and each eye's two poles (every piece needs a marker).
        /// </summary>
        public static MarkerSet OtherTessellationMarkers()
        {
            var markers = new MarkerSet();
            for (int k = 1; k <= 7; k++)
                for (int j = 0; j < 8; j++)
                    markers.Pairs.Add(new MarkerPair(1 + (6 * k - 1) * 64 + 8 * j, 1 + (5 * k - 1) * 56 + 7 * j));
            int sHead = 2 + 47 * 64, tHead = 2 + 39 * 56, sEye = 2 + 9 * 16, tEye = 2 + 7 * 12;
            for (int eye = 0; eye < 2; eye++)
            {
                markers.Pairs.Add(new MarkerPair(sHead + eye * sEye, tHead + eye * tEye));                       // pupil
                markers.Pairs.Add(new MarkerPair(sHead + eye * sEye + sEye - 1, tHead + eye * tEye + tEye - 1)); // back
            }
            return markers;
        }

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
