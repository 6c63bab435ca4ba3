using System;

namespace ExpressionBasis.Geometry
{
    /// <summary>Each vertex's edge neighbours, in one array (compressed rows).</summary>
    public sealed class EdgeLists
    {
        public int[] Start { get; }
        public int[] Neighbour { get; }

        public EdgeLists(int vertexCount, int[] triangles)
        {
            // Each triangle gives each corner two neighbours; duplicates (an edge of two
            // triangles) are removed per vertex after.
            var count = new int[vertexCount + 1];
            for (int t = 0; t + 2 < triangles.Length; t += 3)
                for (int k = 0; k < 3; k++) count[triangles[t + k] + 1] += 2;
            for (int v = 0; v < vertexCount; v++) count[v + 1] += count[v];
            var raw = new int[count[vertexCount]];
            var fill = (int[])count.Clone();
            for (int t = 0; t + 2 < triangles.Length; t += 3)
                for (int k = 0; k < 3; k++)
                {
                    int v = triangles[t + k];
                    raw[fill[v]++] = triangles[t + (k + 1) % 3];
                    raw[fill[v]++] = triangles[t + (k + 2) % 3];
                }
            Start = new int[vertexCount + 1];
            int kept = 0;
            for (int v = 0; v < vertexCount; v++)
            {
                Array.Sort(raw, count[v], count[v + 1] - count[v]);
                int previous = -1;
                for (int k = count[v]; k < count[v + 1]; k++)
                {
                    int w = raw[k];
                    if (w != v && w != previous) raw[kept++] = w;
                    previous = w;
                }
                Start[v + 1] = kept;
            }
            Neighbour = new int[kept];
            Array.Copy(raw, Neighbour, kept);
        }
    }
}
