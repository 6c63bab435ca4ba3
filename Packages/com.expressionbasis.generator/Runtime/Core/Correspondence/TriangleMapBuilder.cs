using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Builds M (equation (6)) from the source deformed onto the target (Sumner &amp; Popović §5.2):
    /// each target triangle is paired with the deformed-source triangle under its centroid, and
    /// each source triangle with the target triangle under its centroid — closest points on the
    /// surface, normals within 90°, within a distance — so M is many-to-many and covers the target.
    /// Target triangles left without a partner take their neighbours' partners, so they deform
    /// with their neighbours instead of floating.
    /// </summary>
    public static class TriangleMapBuilder
    {
        public static TriangleMap Build(Vec3[] deformedSource, int[] sourceTriangles, bool[] sourceValid,
                                        Vec3[] target, int[] targetTriangles, bool[] targetValid,
                                        double maxDistance, PieceMatching pieces, out int propagated)
        {
            int ms = sourceTriangles.Length / 3, mt = targetTriangles.Length / 3;
            var sourceTree = new TriangleTree(deformedSource, sourceTriangles, sourceValid);
            var targetTree = new TriangleTree(target, targetTriangles, targetValid);
            var pairs = new HashSet<long>();
            var partner = new List<int>[mt];
            void Add(int s, int t)
            {
                if (pairs.Add(((long)s << 32) | (uint)t)) (partner[t] ??= new List<int>()).Add(s);
            }
            for (int t = 0; t < mt; t++)
            {
                if (!targetValid[t]) continue;
                var hit = sourceTree.Closest(Centroid(target, targetTriangles, t), targetTree.Normal(t), maxDistance,
                                             pieces?.SourceTrianglePiece, pieces?.SourcePiecesOfTarget[pieces.TargetTrianglePiece[t]]);
                if (hit.Found) Add(hit.Triangle, t);
            }
            for (int s = 0; s < ms; s++)
            {
                if (!sourceValid[s]) continue;
                var hit = targetTree.Closest(Centroid(deformedSource, sourceTriangles, s), sourceTree.Normal(s), maxDistance,
                                             pieces?.TargetTrianglePiece, pieces?.TargetPiecesOfSource[pieces.SourceTrianglePiece[s]]);
                if (hit.Found) Add(s, hit.Triangle);
            }

            // Uncovered target triangles: breadth-first from covered neighbours.
            propagated = 0;
            var neighbours = MeshAdjacency.NeighbourLists(targetTriangles, targetValid);
            var queue = new Queue<int>();
            for (int t = 0; t < mt; t++) if (partner[t] != null) queue.Enqueue(t);
            while (queue.Count > 0)
            {
                int t = queue.Dequeue();
                foreach (int u in neighbours[t])
                {
                    if (partner[u] != null || !targetValid[u]) continue;
                    foreach (int s in partner[t]) Add(s, u);
                    propagated++;
                    queue.Enqueue(u);
                }
            }
            var source = new List<int>(pairs.Count);
            var targetList = new List<int>(pairs.Count);
            for (int t = 0; t < mt; t++)
            {
                if (partner[t] == null) continue;
                partner[t].Sort();
                foreach (int s in partner[t]) { source.Add(s); targetList.Add(t); }
            }
            return new TriangleMap(source.ToArray(), targetList.ToArray(), null, ms, mt);
        }

        /// <summary>Each target vertex as a barycentric point of the deformed source surface
        /// (normals within 90° where possible).</summary>
        public static VertexCorrespondence Vertices(Vec3[] deformedSource, int[] sourceTriangles, bool[] sourceValid,
                                                    Vec3[] target, int[] targetTriangles, PieceMatching pieces)
        {
            var tree = new TriangleTree(deformedSource, sourceTriangles, sourceValid);
            var normals = MeshAdjacency.VertexNormals(target, targetTriangles);
            int n = target.Length;
            var start = new int[n + 1];
            var vertex = new List<int>(3 * n);
            var weight = new List<double>(3 * n);
            for (int v = 0; v < n; v++)
            {
                var allowed = pieces?.SourcesForTargetVertex(v);
                var hit = tree.Closest(target[v], normals[v], double.PositiveInfinity, pieces?.SourceTrianglePiece, allowed);
                if (!hit.Found) hit = tree.Closest(target[v], Vec3.Zero, double.PositiveInfinity, pieces?.SourceTrianglePiece, allowed);
                if (!hit.Found) hit = tree.Closest(target[v], Vec3.Zero);
                if (hit.Found)
                {
                    vertex.Add(sourceTriangles[3 * hit.Triangle]); weight.Add(hit.U);
                    vertex.Add(sourceTriangles[3 * hit.Triangle + 1]); weight.Add(hit.V);
                    vertex.Add(sourceTriangles[3 * hit.Triangle + 2]); weight.Add(hit.W);
                }
                start[v + 1] = vertex.Count;
            }
            return new VertexCorrespondence(start, vertex.ToArray(), weight.ToArray());
        }

        static Vec3 Centroid(Vec3[] p, int[] tri, int t) => (p[tri[3 * t]] + p[tri[3 * t + 1]] + p[tri[3 * t + 2]]) / 3;
    }
}
