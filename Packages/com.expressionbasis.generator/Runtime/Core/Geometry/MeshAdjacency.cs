using System.Collections.Generic;

namespace ExpressionBasis.Geometry
{
    /// <summary>Triangle adjacency across shared edges, and per-vertex normals.</summary>
    public static class MeshAdjacency
    {
        /// <summary>Pairs (i, j), i &lt; j, of used triangles sharing an edge: in the order of j, each
        /// with the first triangle i that had the edge.</summary>
        /// <remarks>The edges are looked up in a short list per lower vertex, not in a
        /// Dictionary&lt;long, int&gt; keyed by a &lt;&lt; 32 | b: long's hash code is a ^ b, which
        /// collides wholesale for the neighbouring indices of a mesh's edges (seconds for 70,000
        /// triangles).</remarks>
        public static List<(int, int)> EdgeNeighbours(int[] triangles, bool[] use)
        {
            var pairs = new List<(int, int)>();
            int m = triangles.Length / 3, n = 0;
            for (int i = 0; i < 3 * m; i++) n = System.Math.Max(n, triangles[i] + 1);
            // Room for every edge under its lower vertex (an edge seen again takes no more).
            var start = new int[n + 1];
            for (int t = 0; t < m; t++)
            {
                if (use != null && !use[t]) continue;
                for (int k = 0; k < 3; k++)
                    start[System.Math.Min(triangles[3 * t + k], triangles[3 * t + (k + 1) % 3]) + 1]++;
            }
            for (int v = 0; v < n; v++) start[v + 1] += start[v];
            var fill = new int[n];
            var upper = new int[start[n]];
            var first = new int[start[n]];
            for (int t = 0; t < m; t++)
            {
                if (use != null && !use[t]) continue;
                for (int k = 0; k < 3; k++)
                {
                    int a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
                    int lo = a < b ? a : b, hi = a < b ? b : a;
                    int p = start[lo], end = p + fill[lo];
                    while (p < end && upper[p] != hi) p++;
                    if (p < end) { if (first[p] != t) pairs.Add((first[p], t)); }
                    else { upper[p] = hi; first[p] = t; fill[lo]++; }
                }
            }
            return pairs;
        }

        /// <summary>For each triangle, the triangles that share an edge with it.</summary>
        public static List<int>[] NeighbourLists(int[] triangles, bool[] use)
        {
            var lists = new List<int>[triangles.Length / 3];
            for (int t = 0; t < lists.Length; t++) lists[t] = new List<int>(3);
            foreach (var (i, j) in EdgeNeighbours(triangles, use))
            {
                lists[i].Add(j);
                lists[j].Add(i);
            }
            return lists;
        }

        /// <summary>Area-weighted vertex normals (unit, or zero where no triangle touches).</summary>
        public static Vec3[] VertexNormals(Vec3[] p, int[] triangles)
        {
            var n = new Vec3[p.Length];
            for (int t = 0; t < triangles.Length / 3; t++)
            {
                int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
                var f = Vec3.Cross(p[b] - p[a], p[c] - p[a]);
                n[a] += f;
                n[b] += f;
                n[c] += f;
            }
            for (int i = 0; i < n.Length; i++) n[i] = n[i].Normalized();
            return n;
        }

        /// <summary>Connected pieces of the vertices through used triangles; −1 for untouched vertices.</summary>
        public static int[] Pieces(int vertexCount, int[] triangles, bool[] use, out int count)
        {
            var parent = new int[vertexCount];
            for (int i = 0; i < vertexCount; i++) parent[i] = -1;
            int Find(int x) { while (parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; } return x; }
            for (int t = 0; t < triangles.Length / 3; t++)
            {
                if (use != null && !use[t]) continue;
                for (int k = 0; k < 3; k++) if (parent[triangles[3 * t + k]] < 0) parent[triangles[3 * t + k]] = triangles[3 * t + k];
                int a = Find(triangles[3 * t]);
                for (int k = 1; k < 3; k++)
                {
                    int b = Find(triangles[3 * t + k]);
                    if (a != b) { parent[b] = a; }
                }
            }
            var label = new int[vertexCount];
            var ids = new Dictionary<int, int>();
            for (int v = 0; v < vertexCount; v++)
            {
                if (parent[v] < 0) { label[v] = -1; continue; }
                int r = Find(v);
                if (!ids.TryGetValue(r, out int id)) { id = ids.Count; ids[r] = id; }
                label[v] = id;
            }
            count = ids.Count;
            return label;
        }
    }
}
