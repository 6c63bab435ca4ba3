using System;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// The points of one shape that the contact search looks at, in a hashed uniform grid over
    /// their positions in the shape: each bucket's points stored contiguously (position,
    /// displacement from the neutral, distance moved, index), with the bucket's box of
    /// displacements and its least distance moved. Those two let <see cref="ContactSearch"/> skip
    /// a whole bucket: two vertices whose displacements differ by little cannot have closed a gap
    /// (a region that moves rigidly, the jaw in jawOpen, holds no contact). Within a bucket the
    /// points run from the one that moves most to the one that moves least, so that a search for
    /// the partners that move less than a given vertex skips the rest. Reused from shape to
    /// shape by one worker: the arrays only grow.
    /// </summary>
    sealed class MotionGrid
    {
        public double InverseCell;
        public int Mask;
        public int[] Start = new int[2];   // bucket b's points are [Start[b], Start[b + 1])
        public int[] Index = Array.Empty<int>();
        public double[] X = Array.Empty<double>(), Y = Array.Empty<double>(), Z = Array.Empty<double>();
        public double[] DX = Array.Empty<double>(), DY = Array.Empty<double>(), DZ = Array.Empty<double>();
        public double[] Motion = Array.Empty<double>();
        /// <summary>Each point's cell (a bucket can hold points of several cells).</summary>
        public long[] CX = Array.Empty<long>(), CY = Array.Empty<long>(), CZ = Array.Empty<long>();
        /// <summary>Per bucket: the displacements' box (6 per bucket: low x, y, z, high x, y, z)
        /// and the least distance moved.</summary>
        public double[] Box = Array.Empty<double>();
        public double[] LeastMotion = Array.Empty<double>();
        int[] _bucketOf = Array.Empty<int>(), _fill = Array.Empty<int>();
        long[] _cx = Array.Empty<long>(), _cy = Array.Empty<long>(), _cz = Array.Empty<long>();

        /// <summary>Fills the grid with points <paramref name="members"/>[0 .. count) (indices into
        /// the position and displacement arrays), in cells of size <paramref name="cell"/>.</summary>
        public void Build(int[] members, int count, double[] px, double[] py, double[] pz,
                          double[] dx, double[] dy, double[] dz, double[] motion, double cell)
        {
            InverseCell = 1 / cell;
            int buckets = 1;
            while (buckets < 2 * Math.Max(count, 1)) buckets <<= 1;
            Mask = buckets - 1;
            Grow(ref Start, buckets + 1);
            Array.Clear(Start, 0, buckets + 1);
            Grow(ref _bucketOf, count);
            Grow(ref _cx, count); Grow(ref _cy, count); Grow(ref _cz, count);
            for (int k = 0; k < count; k++)
            {
                int i = members[k];
                long x = Cell(px[i]), y = Cell(py[i]), z = Cell(pz[i]);
                _cx[k] = x; _cy[k] = y; _cz[k] = z;
                int b = Bucket(x, y, z);
                _bucketOf[k] = b;
                Start[b + 1]++;
            }
            for (int b = 0; b < buckets; b++) Start[b + 1] += Start[b];
            Grow(ref _fill, buckets);
            Array.Copy(Start, _fill, buckets);
            Grow(ref Index, count);
            Grow(ref X, count); Grow(ref Y, count); Grow(ref Z, count);
            Grow(ref DX, count); Grow(ref DY, count); Grow(ref DZ, count);
            Grow(ref Motion, count);
            Grow(ref CX, count); Grow(ref CY, count); Grow(ref CZ, count);
            for (int k = 0; k < count; k++)
            {
                int i = members[k];
                int b = _bucketOf[k];
                // Insertion into the bucket's run, which stays sorted by motion, decreasing (a
                // bucket holds a handful of points).
                int q = _fill[b]++;
                double mv = motion[i];
                while (q > Start[b] && Motion[q - 1] < mv)
                {
                    Move(q - 1, q);
                    q--;
                }
                Index[q] = i;
                X[q] = px[i]; Y[q] = py[i]; Z[q] = pz[i];
                DX[q] = dx[i]; DY[q] = dy[i]; DZ[q] = dz[i];
                Motion[q] = mv;
                CX[q] = _cx[k]; CY[q] = _cy[k]; CZ[q] = _cz[k];
            }
            Grow(ref Box, 6 * buckets);
            Grow(ref LeastMotion, buckets);
            for (int b = 0; b < buckets; b++)
            {
                int s = Start[b], e = Start[b + 1];
                if (s == e) continue;
                double lx = double.MaxValue, ly = double.MaxValue, lz = double.MaxValue;
                double hx = double.MinValue, hy = double.MinValue, hz = double.MinValue, least = double.MaxValue;
                for (int q = s; q < e; q++)
                {
                    lx = Math.Min(lx, DX[q]); hx = Math.Max(hx, DX[q]);
                    ly = Math.Min(ly, DY[q]); hy = Math.Max(hy, DY[q]);
                    lz = Math.Min(lz, DZ[q]); hz = Math.Max(hz, DZ[q]);
                    least = Math.Min(least, Motion[q]);
                }
                Box[6 * b] = lx; Box[6 * b + 1] = ly; Box[6 * b + 2] = lz;
                Box[6 * b + 3] = hx; Box[6 * b + 4] = hy; Box[6 * b + 5] = hz;
                LeastMotion[b] = least;
            }
        }

        void Move(int from, int to)
        {
            Index[to] = Index[from];
            X[to] = X[from]; Y[to] = Y[from]; Z[to] = Z[from];
            DX[to] = DX[from]; DY[to] = DY[from]; DZ[to] = DZ[from];
            Motion[to] = Motion[from];
            CX[to] = CX[from]; CY[to] = CY[from]; CZ[to] = CZ[from];
        }

        public long Cell(double coordinate) => (long)Math.Floor(coordinate * InverseCell);

        public int Bucket(long x, long y, long z)
        {
            ulong h = unchecked((ulong)x * 0x9E3779B97F4A7C15UL ^ (ulong)y * 0xC2B2AE3D27D4EB4FUL ^ (ulong)z * 0x165667B19E3779F9UL);
            return (int)(h >> 32) & Mask;
        }

        static void Grow<T>(ref T[] array, int size)
        {
            if (array.Length < size) array = new T[Math.Max(size, 2 * array.Length)];
        }
    }
}
