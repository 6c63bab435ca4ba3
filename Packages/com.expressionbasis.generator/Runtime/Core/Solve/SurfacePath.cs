using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// "Is there a path along the mesh's edges from a to b shorter than a limit?" — the test that
    /// tells two surfaces (lids, lips) from one surface compressed (<see cref="ContactPairs"/>).
    /// A* with the straight-line distance to b as the estimate, so only the ellipsoid of paths
    /// under the limit is searched. Arrays stamped per query instead of a dictionary: a pair that
    /// is accepted searches its whole ellipsoid (hundreds of vertices), and the contact search
    /// runs this about a thousand times per transfer of the ICT head (issue 8's speed goal). One
    /// instance per thread; the edge lists are shared.
    /// </summary>
    public sealed class SurfacePath
    {
        readonly Vec3[] _p;
        readonly int[] _start, _neighbour;   // vertex v's edge neighbours: _neighbour[_start[v] .. _start[v + 1])
        readonly double[] _g;                // path length from a, valid where _seen[v] == _query
        readonly int[] _seen;
        int _query;
        double[] _heapF = new double[64];
        int[] _heapV = new int[64];

        public SurfacePath(Vec3[] positions, EdgeLists edges)
        {
            _p = positions;
            _start = edges.Start;
            _neighbour = edges.Neighbour;
            _g = new double[positions.Length];
            _seen = new int[positions.Length];
        }

        public bool Shorter(int a, int b, double limit)
        {
            if (++_query == int.MaxValue) { Array.Clear(_seen, 0, _seen.Length); _query = 1; }
            var target = _p[b];
            int count = 0;
            _seen[a] = _query;
            _g[a] = 0;
            Push(ref count, (_p[a] - target).Length, a);
            while (count > 0)
            {
                double f = _heapF[0];
                int v = _heapV[0];
                Pop(ref count);
                if (v == b) return true;
                double gv = _g[v];
                var pv = _p[v];
                if (f > gv + (pv - target).Length + 1e-12 * limit) continue; // a stale entry
                for (int k = _start[v], end = _start[v + 1]; k < end; k++)
                {
                    int w = _neighbour[k];
                    var pw = _p[w];
                    double gw = gv + (pv - pw).Length;
                    double fw = gw + (pw - target).Length;
                    if (fw >= limit) continue;
                    if (_seen[w] == _query && _g[w] <= gw) continue;
                    _seen[w] = _query;
                    _g[w] = gw;
                    Push(ref count, fw, w);
                }
            }
            return false;
        }

        void Push(ref int count, double f, int v)
        {
            if (count == _heapF.Length)
            {
                Array.Resize(ref _heapF, 2 * count);
                Array.Resize(ref _heapV, 2 * count);
            }
            int k = count++;
            while (k > 0)
            {
                int parent = (k - 1) / 2;
                if (_heapF[parent] <= f) break;
                _heapF[k] = _heapF[parent];
                _heapV[k] = _heapV[parent];
                k = parent;
            }
            _heapF[k] = f;
            _heapV[k] = v;
        }

        void Pop(ref int count)
        {
            count--;
            if (count == 0) return;
            double f = _heapF[count];
            int v = _heapV[count];
            int i = 0;
            while (true)
            {
                int l = 2 * i + 1, r = l + 1, m = i;
                double fm = f;
                if (l < count && _heapF[l] < fm) { m = l; fm = _heapF[l]; }
                if (r < count && _heapF[r] < fm) m = r;
                if (m == i) break;
                _heapF[i] = _heapF[m];
                _heapV[i] = _heapV[m];
                i = m;
            }
            _heapF[i] = f;
            _heapV[i] = v;
        }
    }
}
