using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>Why a target vertex is held rather than solved for.</summary>
    public enum FixedKind : byte
    {
        Free = 0,
        /// <summary>No source expression moves it: held at the target neutral (removes drift).</summary>
        Pinned,
        /// <summary>The one vertex of a piece that has no pinned vertex (teeth, an eyeball).</summary>
        Anchor,
        /// <summary>Touched by no usable triangle (unreferenced, or only in degenerate ones).</summary>
        Isolated,
    }

    /// <summary>
    /// Gradients fix shape, not position (algorithm.md §3): every connected piece of the target
    /// needs at least one fixed vertex, else Gᵀ G is singular. This decides which vertices are
    /// fixed; the set is the same for every expression, so one factorization serves them all.
    /// </summary>
    public sealed class FixedVertices
    {
        public FixedKind[] Kind { get; }
        public int ComponentCount { get; }
        public int PinnedCount { get; }
        public int AnchorCount { get; }
        public int IsolatedCount { get; }
        /// <summary>Anchors and isolated vertices: their position follows the mapped source displacement.</summary>
        public int[] Moving { get; }

        FixedVertices(FixedKind[] kind, int components, int[] moving)
        {
            Kind = kind;
            ComponentCount = components;
            Moving = moving;
            foreach (var k in kind)
            {
                if (k == FixedKind.Pinned) PinnedCount++;
                else if (k == FixedKind.Anchor) AnchorCount++;
                else if (k == FixedKind.Isolated) IsolatedCount++;
            }
        }

        public bool IsFixed(int v) => Kind[v] != FixedKind.Free;

        /// <summary>
        /// <paramref name="usedTriangle"/>: target triangles in the least-squares sum.
        /// <paramref name="still"/>: target vertices that no expression moves (null: pin nothing).
        /// A piece (connected by used triangles) without a still vertex gets one anchor, the
        /// vertex nearest its centroid.
        /// </summary>
        public static FixedVertices Plan(Vec3[] target, int[] triangles, bool[] usedTriangle, bool[] still)
        {
            int n = target.Length;
            var parent = new int[n];
            for (int i = 0; i < n; i++) parent[i] = i;
            var touched = new bool[n];
            for (int j = 0; j < usedTriangle.Length; j++)
            {
                if (!usedTriangle[j]) continue;
                int a = triangles[3 * j], b = triangles[3 * j + 1], c = triangles[3 * j + 2];
                touched[a] = touched[b] = touched[c] = true;
                Union(parent, a, b);
                Union(parent, a, c);
            }
            var kind = new FixedKind[n];
            var moving = new List<int>();
            var hasPin = new Dictionary<int, bool>();
            var centroid = new Dictionary<int, (Vec3 sum, int count)>();
            for (int v = 0; v < n; v++)
            {
                if (!touched[v])
                {
                    kind[v] = FixedKind.Isolated;
                    moving.Add(v);
                    continue;
                }
                int r = Find(parent, v);
                bool pin = still != null && still[v];
                if (pin) kind[v] = FixedKind.Pinned;
                hasPin[r] = (hasPin.TryGetValue(r, out var h) && h) || pin;
                centroid.TryGetValue(r, out var cs);
                centroid[r] = (cs.sum + target[v], cs.count + 1);
            }
            var best = new Dictionary<int, (int v, double d)>();
            for (int v = 0; v < n; v++)
            {
                if (!touched[v]) continue;
                int r = Find(parent, v);
                if (hasPin[r]) continue;
                var (sum, count) = centroid[r];
                double d = (target[v] - sum / count).LengthSquared;
                if (!best.TryGetValue(r, out var b) || d < b.d) best[r] = (v, d);
            }
            foreach (var b in best.Values)
            {
                kind[b.v] = FixedKind.Anchor;
                moving.Add(b.v);
            }
            moving.Sort();
            return new FixedVertices(kind, hasPin.Count, moving.ToArray());
        }

        static int Find(int[] p, int x)
        {
            while (p[x] != x) { p[x] = p[p[x]]; x = p[x]; }
            return x;
        }

        static void Union(int[] p, int a, int b)
        {
            a = Find(p, a);
            b = Find(p, b);
            if (a != b) p[a < b ? b : a] = a < b ? a : b;
        }
    }
}
