using System;
using System.Collections.Generic;
using System.Globalization;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// The coordinates an input mesh may have: what the solve can carry (issue 7: a target with
    /// `v 1e200 0 0` ended in Math.NET's "algorithm failed to converge", one with 1e150 gave outputs
    /// near 1e148 and exit 0). <see cref="ObjMesh.Read"/> checks every file it reads, naming the
    /// file and the vertex's line.
    /// <list type="bullet">
    /// <item>|coordinate| ≤ <see cref="MaxMagnitude"/> (1e100): the alignment and the solve form
    /// squares and products of coordinates, which overflow from about 1e154 (a whole mesh scaled
    /// by 1e200 failed to converge). No real mesh comes near: the observable universe is 5e61
    /// Planck lengths.</item>
    /// <item>|coordinate| ≤ <see cref="MaxEdgeRatio"/> (1e15) × the median edge length of the
    /// faces. At 1e15 edges from the origin a double's spacing is a fifth of an edge, so such a
    /// vertex, or a mesh so far away, cannot be told from its neighbours: the coordinate is a
    /// misplaced vertex or a wrong unit. The raw coordinate is measured (not the distance from a
    /// centre) because precision is lost at the coordinate, wherever the mesh's centre is; a mesh
    /// in metres, kilometres or far from the origin passes unless its edges drown in rounding.
    /// The median is robust: a few stray vertices do not move it; an unused stray vertex within
    /// 1e15 edges passes. Zero-length edges are left out of the median (a mesh with many
    /// collapsed faces keeps its scale); a mesh whose edges are all zero gets no relative check
    /// (the solve's degeneracy checks say what is wrong with it).</item>
    /// </list>
    /// Non-finite numbers never get this far: the reader refuses them.
    /// </summary>
    public static class CoordinateRange
    {
        public const double MaxMagnitude = 1e100;
        public const double MaxEdgeRatio = 1e15;

        /// <summary>The median length of the faces' edges (each polygon's sides, shared edges
        /// counted from both faces), leaving out zero lengths; 0 when every edge has length 0.</summary>
        public static double MedianEdgeLength(ObjMesh mesh) =>
            MedianEdgeLength(mesh.Positions, mesh.FaceStart, mesh.FaceCount, mesh.CornerPosition);

        /// <summary>The same over faces given as arrays (<paramref name="faceStart"/> holds
        /// <paramref name="faceCount"/> + 1 entries; the arrays may be longer).</summary>
        static double MedianEdgeLength(Vec3[] p, int[] faceStart, int faceCount, int[] corner)
        {
            var lengths = new double[faceStart[faceCount]];
            int n = 0;
            for (int f = 0; f < faceCount; f++)
            {
                int a = faceStart[f], e = faceStart[f + 1];
                for (int c = a; c < e; c++)
                {
                    double l = Distance(p[corner[c]], p[corner[c + 1 < e ? c + 1 : a]]);
                    if (l > 0) lengths[n++] = l;
                }
            }
            return n == 0 ? 0 : Select(lengths, n, n / 2);
        }

        /// <summary>Throws <see cref="ObjFormatException"/> for the first vertex (in file order)
        /// out of range; <paramref name="lines"/>[i] is vertex i's line in <paramref name="file"/>.</summary>
        internal static void Check(ObjMesh mesh, string file, IReadOnlyList<int> lines)
        {
            string problem = FirstProblem(mesh.Positions, mesh.FaceStart, mesh.FaceCount, mesh.CornerPosition, out int vertex);
            if (problem != null) throw new ObjFormatException(file, Line(lines, vertex), problem);
        }

        /// <summary>Whether every coordinate is in range (<see cref="Check"/> would not throw): the
        /// byte reader's test, which leaves the message and its line to the text path.</summary>
        internal static bool Within(Vec3[] positions, int[] faceStart, int faceCount, int[] corner) =>
            FirstProblem(positions, faceStart, faceCount, corner, out _) == null;

        internal static bool Within(ObjMesh mesh) => Within(mesh.Positions, mesh.FaceStart, mesh.FaceCount, mesh.CornerPosition);

        /// <summary>What is wrong with the first vertex (in file order) out of range, and which
        /// vertex it is; null where every one is in range.</summary>
        static string FirstProblem(Vec3[] p, int[] faceStart, int faceCount, int[] corner, out int vertex)
        {
            double largest = 0;
            for (int i = 0; i < p.Length; i++)
            {
                double c = Largest(p[i]);
                vertex = i;
                if (Math.Abs(c) > MaxMagnitude)
                    return $"vertex coordinate {Format(c)} is beyond ±1e100: more than the solve can carry (it multiplies coordinates, which would overflow)";
                if (Math.Abs(c) > largest) largest = Math.Abs(c);
            }
            vertex = -1;
            if (SurelyWithinEdgeRatio(p, faceStart, faceCount, corner, largest)) return null;
            double median = MedianEdgeLength(p, faceStart, faceCount, corner);
            if (median == 0) return null;
            double limit = MaxEdgeRatio * median;
            for (int i = 0; i < p.Length; i++)
            {
                double c = Largest(p[i]);
                vertex = i;
                if (Math.Abs(c) > limit)
                    return $"vertex coordinate {Format(c)} is {(Math.Abs(c) / median).ToString("G3", CultureInfo.InvariantCulture)} times the mesh's median edge length " +
                           $"({median.ToString("G6", CultureInfo.InvariantCulture)}); the solve carries coordinates up to 1e15 times it, where a double still resolves an edge: " +
                           "is this vertex misplaced, or the unit wrong?";
            }
            vertex = -1;
            return null;
        }

        /// <summary>
        /// True where the median edge is certainly at least <paramref name="largest"/> / 1e15, so
        /// that no coordinate fails the relative check: at most n/2 of the n nonzero edges are
        /// shorter than that bound. It needs no array of lengths, no square root and no selection
        /// (the median took a fifth of an ICT expression's read), and decides with a margin of
        /// 1e-6 on squared lengths, far above their rounding; where it cannot decide (a mesh that
        /// is near or over the limit, or so small that squares underflow) it says false and the
        /// exact median decides, as before.
        /// </summary>
        static bool SurelyWithinEdgeRatio(Vec3[] p, int[] start, int faceCount, int[] corner, double largest)
        {
            double bound = largest / MaxEdgeRatio * (1 + 1e-9); // MaxEdgeRatio × bound rounds to ≥ largest
            if (!(bound > 1e-140)) return false; // bound² and the edges' squares could underflow
            double below = bound * bound * (1 + 1e-6);
            int nonzero = 0, shorter = 0;
            for (int f = 0; f < faceCount; f++)
            {
                int a = start[f], e = start[f + 1];
                for (int c = a; c < e; c++)
                {
                    Vec3 u = p[corner[c]], v = p[corner[c + 1 < e ? c + 1 : a]];
                    double x = u.X - v.X, y = u.Y - v.Y, z = u.Z - v.Z;
                    if (x == 0 && y == 0 && z == 0) continue; // a zero edge, left out of the median
                    nonzero++;
                    if (x * x + y * y + z * z < below) shorter++;
                }
            }
            // The median is the (n/2)-th smallest (from 0): at least the bound when at most n/2 are shorter.
            return nonzero == 0 || shorter <= nonzero / 2;
        }

        static int Line(IReadOnlyList<int> lines, int i) => lines != null && i < lines.Count ? lines[i] : 0;

        static string Format(double c) => c.ToString("G6", CultureInfo.InvariantCulture);

        /// <summary>The coordinate of largest magnitude, with its sign.</summary>
        static double Largest(Vec3 v)
        {
            double c = v.X;
            if (Math.Abs(v.Y) > Math.Abs(c)) c = v.Y;
            if (Math.Abs(v.Z) > Math.Abs(c)) c = v.Z;
            return c;
        }

        /// <summary>|a − b| without overflow or underflow of the squares.</summary>
        static double Distance(Vec3 a, Vec3 b)
        {
            double x = Math.Abs(a.X - b.X), y = Math.Abs(a.Y - b.Y), z = Math.Abs(a.Z - b.Z);
            double m = Math.Max(x, Math.Max(y, z));
            if (m == 0 || double.IsInfinity(m)) return m;
            x /= m; y /= m; z /= m;
            return m * Math.Sqrt(x * x + y * y + z * z);
        }

        /// <summary>The k-th smallest of a[0..n) (Hoare's selection, reordering a; a file made
        /// to defeat the pivot choice falls back to a sort after 64 rounds, so never quadratic).</summary>
        static double Select(double[] a, int n, int k)
        {
            int lo = 0, hi = n - 1;
            for (int round = 0; lo < hi; round++)
            {
                if (round == 64)
                {
                    Array.Sort(a, lo, hi - lo + 1);
                    return a[k];
                }
                double pivot = a[lo + (hi - lo) / 2];
                int i = lo, j = hi;
                while (i <= j)
                {
                    while (a[i] < pivot) i++;
                    while (a[j] > pivot) j--;
                    if (i <= j) { double t = a[i]; a[i] = a[j]; a[j] = t; i++; j--; }
                }
                if (k <= j) hi = j;
                else if (k >= i) lo = i;
                else return a[k];
            }
            return a[k];
        }
    }
}
