using System.Collections.Generic;

namespace ExpressionBasis.Geometry
{
    /// <summary>Axis-aligned bounds; the diagonal is the yardstick for every relative tolerance.</summary>
    public static class Bounds
    {
        public static double Diagonal(IReadOnlyList<Vec3> points)
        {
            if (points.Count == 0) return 0;
            Vec3 lo = points[0], hi = points[0];
            for (int i = 1; i < points.Count; i++)
            {
                lo = Vec3.Min(lo, points[i]);
                hi = Vec3.Max(hi, points[i]);
            }
            return (hi - lo).Length;
        }
    }
}
