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
        HashedCells _cells;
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
            int count = vertices.Count;
            _cells = new HashedCells(count, cell);
            int buckets = _cells.BucketCount;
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
                int b = _cells.Of(shape[vertices[i]]);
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
            var cells = _cells.Around(p, radius);
            for (long i = cells.X0; i <= cells.X1; i++)
            for (long j = cells.Y0; j <= cells.Y1; j++)
            for (long k = cells.Z0; k <= cells.Z1; k++)
            {
                int bucket = _cells.Of(i, j, k);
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
