using System;
using System.Collections.Generic;
using CSparse.Storage;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// The constant part of the correspondence energy, w_I E_I + w_S E_S, as normal equations
    /// AᵀA x = Aᵀ r over the free unknowns (fixed ones moved to the right-hand side), assembled
    /// straight into column-compressed storage.
    /// <para>
    /// A triangle's T = Σₖ xₖ cₖᵀ over its three vertices and its fourth vertex, so row d of its
    /// equations, per coordinate, is Σₖ cₖ[d] xₖ. The identity term of triangle t is the rows
    /// Σₖ cₖ[d] xₖ ≈ e_d (d = 0, 1, 2) over its four unknowns; the smoothness term of an
    /// edge-adjacent pair (i, j) is the rows Σₖ c_{i,k}[d] x_{i,k} − Σₖ c_{j,k}[d] x_{j,k} ≈ 0 over
    /// their eight. The three rows of one such element share their unknowns, so its contribution to
    /// AᵀA is w cₖ·c_l for each pair of its unknowns.
    /// </para>
    /// <para>
    /// Why not CSparse's coordinate storage: the rows give about 3.5 million triplets for the
    /// 9,409-vertex ICT face (56 MB, then a sort of every column), where the element matrices and
    /// the pattern, worked out first from which elements touch which unknowns, need a tenth of the
    /// work. The pattern is the one the triplets gave (an entry wherever some row has non-zero
    /// coefficients at both unknowns), so the ordering and the factorization's structure do not
    /// change; only the order of the additions in an entry does (the last bits).
    /// </para>
    /// </summary>
    public sealed class CorrespondenceTerms
    {
        /// <summary>The upper triangle of AᵀA (rows sorted in each column; every diagonal entry present).</summary>
        public CompressedColumnStorage<double> Matrix { get; }
        /// <summary>Position of each column's diagonal entry among <see cref="Matrix"/>'s values.</summary>
        public int[] Diagonal { get; }
        public double[] Rx { get; }
        public double[] Ry { get; }
        public double[] Rz { get; }

        // The elements (one per usable triangle, one per adjacent pair), their unknowns and the
        // coefficient vectors cₖ (negated for the second triangle of a pair), by element.
        readonly int[] _start;
        readonly int[] _unknown;
        readonly Vec3[] _coef;
        readonly double[] _weight;
        readonly bool[] _identity;

        /// <param name="tri">Source triangles (3 vertex indices each).</param>
        /// <param name="valid">Triangles that are fitted.</param>
        /// <param name="fourth">Each fitted triangle's fourth-vertex unknown (−1 otherwise).</param>
        /// <param name="coefficients">cₖ for each triangle: 4 per triangle (its vertices, then its fourth).</param>
        /// <param name="neighbours">Edge-adjacent pairs of fitted triangles.</param>
        /// <param name="column">Unknown → column of the system, −1 for a fixed unknown.</param>
        /// <param name="fixedValue">The value of each fixed unknown.</param>
        public CorrespondenceTerms(int[] tri, bool[] valid, int[] fourth, Vec3[] coefficients, List<(int, int)> neighbours,
                                   int[] column, int size, Vec3[] fixedValue, CorrespondenceOptions options)
        {
            int m = valid.Length;
            int elements = 0, entries = 0;
            // A zero weight gives no rows at all (as rows with zero coefficients give no entries).
            bool identity = options.IdentityWeight != 0, smooth = options.SmoothnessWeight != 0;
            if (identity) for (int t = 0; t < m; t++) if (valid[t]) { elements++; entries += 4; }
            if (smooth) { elements += neighbours.Count; entries += 8 * neighbours.Count; }
            _start = new int[elements + 1];
            _unknown = new int[entries];
            _coef = new Vec3[entries];
            _weight = new double[elements];
            _identity = new bool[elements];
            int e = 0, q = 0;
            void Corners(int t, double sign)
            {
                for (int k = 0; k < 4; k++)
                {
                    _unknown[q] = k < 3 ? tri[3 * t + k] : fourth[t];
                    _coef[q++] = sign * coefficients[4 * t + k];
                }
            }
            if (identity)
                for (int t = 0; t < m; t++)
                {
                    if (!valid[t]) continue;
                    Corners(t, 1);
                    _weight[e] = options.IdentityWeight;
                    _identity[e] = true;
                    _start[++e] = q;
                }
            if (smooth)
                foreach (var (i, j) in neighbours)
                {
                    Corners(i, 1);
                    Corners(j, -1);
                    _weight[e] = options.SmoothnessWeight;
                    _start[++e] = q;
                }

            var (columnPointers, rowIndices) = Pattern(column, size);
            var values = new double[rowIndices.Length];
            Rx = new double[size];
            Ry = new double[size];
            Rz = new double[size];
            AddElements(column, fixedValue, columnPointers, rowIndices, values);
            Matrix = new CSparse.Double.SparseMatrix(size, size, values, rowIndices, columnPointers);
            Diagonal = new int[size];
            for (int c = 0; c < size; c++) Diagonal[c] = Find(rowIndices, columnPointers[c], columnPointers[c + 1], c);
        }

        /// <summary>Which coordinates d have cₖ[d] ≠ 0, as bits: two unknowns of an element share
        /// an entry of AᵀA only where some row has both.</summary>
        static int Mask(Vec3 c) => (c.X != 0 ? 1 : 0) | (c.Y != 0 ? 2 : 0) | (c.Z != 0 ? 4 : 0);

        /// <summary>The upper triangle's pattern: for each column, the columns at or above it that
        /// share a row with it, sorted, and the diagonal.</summary>
        (int[] columnPointers, int[] rowIndices) Pattern(int[] column, int size)
        {
            int elements = _weight.Length;
            // Which elements touch each column (an element once per column).
            var touchStart = new int[size + 1];
            var stamp = new int[size];
            for (int c = 0; c < size; c++) stamp[c] = -1;
            for (int e = 0; e < elements; e++)
                for (int p = _start[e]; p < _start[e + 1]; p++)
                {
                    int c = column[_unknown[p]];
                    if (c >= 0 && stamp[c] != e) { stamp[c] = e; touchStart[c + 1]++; }
                }
            for (int c = 0; c < size; c++) touchStart[c + 1] += touchStart[c];
            var touch = new int[touchStart[size]];
            var next = (int[])touchStart.Clone();
            for (int c = 0; c < size; c++) stamp[c] = -1;
            for (int e = 0; e < elements; e++)
                for (int p = _start[e]; p < _start[e + 1]; p++)
                {
                    int c = column[_unknown[p]];
                    if (c >= 0 && stamp[c] != e) { stamp[c] = e; touch[next[c]++] = e; }
                }

            // Column by column: the rows r ≤ c that some element pairs with c.
            var pointers = new int[size + 1];
            var rows = new List<int>(16 * size);
            for (int c = 0; c < size; c++) stamp[c] = -1;
            var found = new List<int>(64);
            for (int c = 0; c < size; c++)
            {
                found.Clear();
                stamp[c] = c;
                found.Add(c); // the diagonal, always (the rounds add their weights there)
                for (int te = touchStart[c]; te < touchStart[c + 1]; te++)
                {
                    int e = touch[te];
                    for (int pl = _start[e]; pl < _start[e + 1]; pl++)
                    {
                        if (column[_unknown[pl]] != c) continue;
                        int ml = Mask(_coef[pl]);
                        for (int pk = _start[e]; pk < _start[e + 1]; pk++)
                        {
                            int r = column[_unknown[pk]];
                            if (r < 0 || r > c || stamp[r] == c || (Mask(_coef[pk]) & ml) == 0) continue;
                            stamp[r] = c;
                            found.Add(r);
                        }
                    }
                }
                found.Sort();
                rows.AddRange(found);
                pointers[c + 1] = rows.Count;
            }
            return (pointers, rows.ToArray());
        }

        /// <summary>Each element's w cₖ·c_l into the pattern, and its right-hand sides: per row d,
        /// w cₖ[d] (r_d − Σ over fixed unknowns c_f[d] x_f), r_d = e_d for identity, 0 for smoothness.</summary>
        void AddElements(int[] column, Vec3[] fixedValue, int[] pointers, int[] rowIndices, double[] values)
        {
            for (int e = 0; e < _weight.Length; e++)
            {
                int start = _start[e], end = _start[e + 1];
                double w = _weight[e];
                for (int pl = start; pl < end; pl++)
                {
                    int cl = column[_unknown[pl]];
                    if (cl < 0) continue;
                    var coefL = _coef[pl];
                    int ml = Mask(coefL);
                    for (int pk = start; pk < end; pk++)
                    {
                        int ck = column[_unknown[pk]];
                        if (ck < 0 || ck > cl || (Mask(_coef[pk]) & ml) == 0) continue; // no row has both
                        values[Find(rowIndices, pointers[cl], pointers[cl + 1], ck)] += w * Vec3.Dot(_coef[pk], coefL);
                    }
                }
                // Right-hand sides, row by row.
                for (int d = 0; d < 3; d++)
                {
                    Vec3 r = _identity[e] ? (d == 0 ? new Vec3(1, 0, 0) : d == 1 ? new Vec3(0, 1, 0) : new Vec3(0, 0, 1)) : Vec3.Zero;
                    for (int p = start; p < end; p++)
                        if (column[_unknown[p]] < 0) r -= _coef[p][d] * fixedValue[_unknown[p]];
                    for (int p = start; p < end; p++)
                    {
                        int c = column[_unknown[p]];
                        double cd = _coef[p][d];
                        if (c < 0 || cd == 0) continue;
                        double a = w * cd;
                        Rx[c] += a * r.X;
                        Ry[c] += a * r.Y;
                        Rz[c] += a * r.Z;
                    }
                }
            }
        }

        /// <summary>The position of row <paramref name="row"/> among the sorted rows [start, end).</summary>
        static int Find(int[] rows, int start, int end, int row)
        {
            int lo = start, hi = end - 1;
            while (lo <= hi)
            {
                int mid = (lo + hi) >> 1;
                int r = rows[mid];
                if (r == row) return mid;
                if (r < row) lo = mid + 1; else hi = mid - 1;
            }
            throw new InvalidOperationException("an entry outside the analysed pattern");
        }
    }
}
