using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// A uniform grid over points for "is any point within one cell of p?": cells hashed into
    /// buckets, and each bucket's points stored contiguously (index and position), so a query
    /// reads at most 27 short runs of memory (closure's check asks it for every vertex near a
    /// shape's contacts). Written here because a dictionary of lists cost more than the test
    /// itself; the contact search has its own grid with the pair test inside
    /// (<see cref="ContactGrid"/>). Buckets that also carried the box of their points'
    /// displacements, to skip regions that move alike, were tried there and measured no faster
    /// (0.83× on the ICT head onto a face). Points of another cell that share a bucket are
    /// tested too; the distance test drops them.
    /// </summary>
    public sealed class PointGrid
    {
        readonly HashedCells _cells;
        readonly int[] _start;   // bucket b's points are _x/_y/_z[_start[b] .. _start[b + 1])
        readonly double[] _x, _y, _z;

        /// <summary>The points p[i] with include[i] (null: all), in cells of size <paramref name="cell"/>.</summary>
        public PointGrid(Vec3[] points, bool[] include, double cell)
        {
            int count = 0;
            for (int i = 0; i < points.Length; i++) if (include == null || include[i]) count++;
            _cells = new HashedCells(count, cell);
            int buckets = _cells.BucketCount;
            var bucketOf = new int[points.Length];
            _start = new int[buckets + 1];
            for (int i = 0; i < points.Length; i++)
            {
                if (include != null && !include[i]) continue;
                int b = _cells.Of(points[i]);
                bucketOf[i] = b;
                _start[b + 1]++;
            }
            for (int b = 0; b < buckets; b++) _start[b + 1] += _start[b];
            var fill = new int[buckets];
            Array.Copy(_start, fill, buckets);
            _x = new double[count]; _y = new double[count]; _z = new double[count];
            for (int i = 0; i < points.Length; i++)
            {
                if (include != null && !include[i]) continue;
                int k = fill[bucketOf[i]]++;
                _x[k] = points[i].X; _y[k] = points[i].Y; _z[k] = points[i].Z;
            }
        }

        /// <summary>Whether any point lies within <paramref name="radius"/> (at most the cell size)
        /// of p: the cells the ball around p overlaps, stopping at the first point found.</summary>
        public bool AnyWithin(Vec3 p, double radius)
        {
            double r2 = radius * radius;
            var cells = _cells.Around(p, radius);
            for (long i = cells.X0; i <= cells.X1; i++)
            for (long j = cells.Y0; j <= cells.Y1; j++)
            for (long k = cells.Z0; k <= cells.Z1; k++)
            {
                int b = _cells.Of(i, j, k);
                for (int q = _start[b], end = _start[b + 1]; q < end; q++)
                {
                    double dx = _x[q] - p.X, dy = _y[q] - p.Y, dz = _z[q] - p.Z;
                    if (dx * dx + dy * dy + dz * dz <= r2) return true;
                }
            }
            return false;
        }
    }
}
