using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The contact search's grid over one shape's vertices (<see cref="ContactSearch"/>): a
    /// uniform grid hashed into buckets like <see cref="PointGrid"/>, but each bucket's vertices
    /// carry what the pair test reads — shape and neutral position, motion, piece — in one cache
    /// line each, and the test runs inside the scan. A ball query returns a few candidates instead of the
    /// hundreds of same-surface neighbours around each moving vertex (1.17 M of them per transfer
    /// of the ICT head against 5,800 candidates), read from one run of memory each instead of four
    /// arrays at random. Rebuilt per shape into the same arrays: one per worker thread.
    /// </summary>
    sealed class ContactGrid
    {
        double _inverseCell;
        int _mask;
        int[] _start = new int[1];
        int[] _bucketOf = new int[0];
        Entry[] _entry = new Entry[0];

        /// <summary>One vertex as the pair test reads it: 64 bytes, one cache line.</summary>
        struct Entry
        {
            public double X, Y, Z, Motion, NX, NY, NZ;
            public int Index, Piece;
        }

        /// <summary>Fills the grid with <paramref name="vertices"/> (their shape positions), cells
        /// of size <paramref name="cell"/>; <paramref name="piece"/> may be null (one piece).</summary>
        public void Build(List<int> vertices, Vec3[] shape, Vec3[] neutral, double[] motion, int[] piece, double cell)
        {
            _inverseCell = 1 / cell;
            int count = vertices.Count;
            int buckets = 1;
            while (buckets < 2 * Math.Max(count, 1)) buckets <<= 1;
            _mask = buckets - 1;
            if (_start.Length < buckets + 1) _start = new int[buckets + 1];
            else Array.Clear(_start, 0, buckets + 1);
            if (_entry.Length < count)
            {
                int capacity = Math.Max(count, 2 * _entry.Length);
                _bucketOf = new int[capacity];
                _entry = new Entry[capacity];
            }
            for (int i = 0; i < count; i++)
            {
                int b = Bucket(shape[vertices[i]]);
                _bucketOf[i] = b;
                _start[b + 1]++;
            }
            for (int b = 0; b < buckets; b++) _start[b + 1] += _start[b];
            // Fill each bucket from its end down, leaving _start[b] at the bucket's first slot.
            for (int b = buckets; b > 0; b--) _start[b] = _start[b - 1];
            for (int i = 0; i < count; i++)
            {
                int v = vertices[i];
                ref var entry = ref _entry[_start[_bucketOf[i] + 1]++];
                entry.Index = v;
                entry.Piece = piece != null ? piece[v] : 0;
                var p = shape[v];
                entry.X = p.X; entry.Y = p.Y; entry.Z = p.Z;
                var q = neutral[v];
                entry.NX = q.X; entry.NY = q.Y; entry.NZ = q.Z;
                entry.Motion = motion[v];
            }
        }

        int Bucket(Vec3 p) => Bucket((long)Math.Floor(p.X * _inverseCell), (long)Math.Floor(p.Y * _inverseCell), (long)Math.Floor(p.Z * _inverseCell));

        int Bucket(long x, long y, long z)
        {
            ulong h = unchecked((ulong)x * 0x9E3779B97F4A7C15UL ^ (ulong)y * 0xC2B2AE3D27D4EB4FUL ^ (ulong)z * 0x165667B19E3779F9UL);
            return (int)(h >> 32) & _mask;
        }

        /// <summary>
        /// Adds to <paramref name="into"/> each vertex b within <paramref name="radius"/> (at most
        /// the cell size) of a's shape position <paramref name="p"/> that makes a pair with a by the
        /// rule of <see cref="ContactPairs"/> and is looked at from a: same piece, b moves less
        /// than a (or as much, with a smaller index), |x_a − x_b| at most <paramref name="touch"/> in the shape, above
        /// <paramref name="apart"/> in the neutral and the shape distance at most
        /// <paramref name="ratio"/> times the neutral one. The surface-path test is the caller's.
        /// </summary>
        public void Candidates(int a, Vec3 p, Vec3 n, double motion, int piece, double radius,
                               double touch, double apart, double ratio, List<ContactPair> into)
        {
            double r2 = radius * radius;
            long x0 = (long)Math.Floor((p.X - radius) * _inverseCell), x1 = (long)Math.Floor((p.X + radius) * _inverseCell);
            long y0 = (long)Math.Floor((p.Y - radius) * _inverseCell), y1 = (long)Math.Floor((p.Y + radius) * _inverseCell);
            long z0 = (long)Math.Floor((p.Z - radius) * _inverseCell), z1 = (long)Math.Floor((p.Z + radius) * _inverseCell);
            for (long i = x0; i <= x1; i++)
            for (long j = y0; j <= y1; j++)
            for (long k = z0; k <= z1; k++)
            {
                int bucket = Bucket(i, j, k);
                for (int q = _start[bucket], end = _start[bucket + 1]; q < end; q++)
                {
                    ref var entry = ref _entry[q];
                    double dx = p.X - entry.X, dy = p.Y - entry.Y, dz = p.Z - entry.Z;
                    double s2 = dx * dx + dy * dy + dz * dz;
                    if (s2 > r2) continue;
                    double mb = entry.Motion;
                    int b = entry.Index;
                    if (mb > motion || (mb == motion && b <= a) || entry.Piece != piece) continue; // b == a, or looked at from b
                    double d1 = Math.Sqrt(s2);
                    if (d1 > touch) continue;
                    double ex = n.X - entry.NX, ey = n.Y - entry.NY, ez = n.Z - entry.NZ;
                    double d0 = Math.Sqrt(ex * ex + ey * ey + ez * ez);
                    if (!(d0 > apart) || d1 > ratio * d0) continue;
                    into.Add(new ContactPair(Math.Min(a, b), Math.Max(a, b), d0, d1));
                }
            }
        }
    }
}
