using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The cells of a uniform grid hashed into a power-of-two number of buckets, for the two point
    /// grids (<see cref="PointGrid"/>, <see cref="ContactGrid"/>): which bucket a point or a cell
    /// falls in, and which cells a ball overlaps. Two cells may share a bucket; the grids' distance
    /// tests drop the points of the other.
    /// </summary>
    readonly struct HashedCells
    {
        readonly double _inverseCell;
        readonly int _mask;

        /// <summary>Cells of size <paramref name="cell"/>, about two buckets per point of <paramref name="count"/>.</summary>
        public HashedCells(int count, double cell)
        {
            int buckets = 1;
            while (buckets < 2 * Math.Max(count, 1)) buckets <<= 1;
            _mask = buckets - 1;
            _inverseCell = 1 / cell;
        }

        public int BucketCount => _mask + 1;

        public int Of(Vec3 p) => Of(Cell(p.X), Cell(p.Y), Cell(p.Z));

        public int Of(long x, long y, long z)
        {
            ulong h = unchecked((ulong)x * 0x9E3779B97F4A7C15UL ^ (ulong)y * 0xC2B2AE3D27D4EB4FUL ^ (ulong)z * 0x165667B19E3779F9UL);
            return (int)(h >> 32) & _mask;
        }

        long Cell(double c) => (long)Math.Floor(c * _inverseCell);

        /// <summary>The cells the ball of <paramref name="radius"/> around p overlaps, per axis
        /// from the first to the last (up to three each where the radius is at most a cell, two
        /// where it is at most half of one).</summary>
        public Range Around(Vec3 p, double radius) => new Range
        {
            X0 = Cell(p.X - radius), X1 = Cell(p.X + radius),
            Y0 = Cell(p.Y - radius), Y1 = Cell(p.Y + radius),
            Z0 = Cell(p.Z - radius), Z1 = Cell(p.Z + radius),
        };

        public struct Range
        {
            public long X0, X1, Y0, Y1, Z0, Z1;
        }
    }
}
