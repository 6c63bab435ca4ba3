using System;
using System.Collections.Generic;
using System.Threading.Tasks;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Builds M (equation (6)) from the source deformed onto the target (Sumner &amp; Popović §5.2):
    /// each target triangle is paired with the deformed-source triangle under its centroid, and
    /// each source triangle with the target triangle under its centroid — closest points on the
    /// surface, normals within 90°, within a distance, and only where no other part of the
    /// query's own mesh is much nearer (<see cref="MutualClosest"/>) — so M is many-to-many and
    /// covers the target as far as the template reaches.
    /// <para>
    /// Target triangles left without a partner take their neighbours' partners, ring by ring
    /// (each the union of its neighbours' one ring nearer), for at most <c>rings</c> rings. An
    /// uncovered region that lies within those rings everywhere (a hole in the fit, a thin strip
    /// at its border) is filled at full weight, so it deforms with its neighbours. A larger one is
    /// beyond the template's reach (the neck and torso under a face template, the back of a head):
    /// its first rings get the partners at weights falling as 1 − r / (rings + 1), so that the
    /// template's gradients fade out over them, and the rest no partner at all: the transfer
    /// keeps it close to the neutral and holds what lies far beyond (<see cref="Solve.TargetCoverage"/>).
    /// Nothing travels farther than <c>rings</c> triangles, so a chin's jawOpen gradient cannot
    /// run down a neck.
    /// </para>
    /// </summary>
    public static class TriangleMapBuilder
    {
        public static TriangleMap Build(Vec3[] deformedSource, int[] sourceTriangles, bool[] sourceValid,
                                        Vec3[] target, int[] targetTriangles, bool[] targetValid,
                                        double maxDistance, PieceMatching pieces, int rings, out int propagated,
                                        TriangleTree sourceTree = null, TriangleTree targetTree = null)
        {
            int ms = sourceTriangles.Length / 3, mt = targetTriangles.Length / 3;
            // The two trees side by side; a caller that has them (over the same triangles) passes them.
            var parallel = new ParallelOptions { MaxDegreeOfParallelism = Environment.ProcessorCount };
            Parallel.Invoke(parallel,
                () => sourceTree ??= new TriangleTree(deformedSource, sourceTriangles, sourceValid),
                () => targetTree ??= new TriangleTree(target, targetTriangles, targetValid));
            double tolerance = MutualClosest.Tolerance * CorrespondenceSolver.MeanEdgeLength(target, targetTriangles);
            // Each target triangle's partners, each once. A linear search of its own short list
            // (a few entries, a few dozen after the rings), not a set of (s, t) keys: a HashSet<long>
            // hashes s << 32 | t to s ^ t, which collides wholesale for matched meshes (s ≈ t) and
            // cost seconds.
            var partner = new List<int>[mt];
            int pairCount = 0;
            void Add(int s, int t)
            {
                var list = partner[t] ??= new List<int>(4);
                if (list.Contains(s)) return;
                list.Add(s);
                pairCount++;
            }
            // The closest-point queries in parallel (each its own triangle), the pairs added in
            // triangle order as before, so M does not depend on the scheduling.
            var targetHit = new int[mt];
            Parallel.For(0, mt, parallel, t =>
            {
                targetHit[t] = -1;
                if (!targetValid[t]) return;
                if (pieces != null && !pieces.IsMarkedTarget(pieces.TargetTrianglePiece[t])) return; // no counterpart
                var hit = sourceTree.Closest(Centroid(target, targetTriangles, t), targetTree.Normal(t), maxDistance,
                                             pieces?.SourceTrianglePiece, pieces?.SourcePiecesOfTarget[pieces.TargetTrianglePiece[t]]);
                if (hit.Found && !MutualClosest.AnotherPartIsNearer(targetTree, hit.Point, sourceTree.Normal(hit.Triangle), hit.Distance, tolerance,
                                                                   pieces?.TargetTrianglePiece, pieces?.TargetPiecesOfSource[pieces.SourceTrianglePiece[hit.Triangle]]))
                    targetHit[t] = hit.Triangle;
            });
            var sourceHit = new int[ms];
            Parallel.For(0, ms, parallel, s =>
            {
                sourceHit[s] = -1;
                if (!sourceValid[s]) return;
                var hit = targetTree.Closest(Centroid(deformedSource, sourceTriangles, s), sourceTree.Normal(s), maxDistance,
                                             pieces?.TargetTrianglePiece, pieces?.TargetPiecesOfSource[pieces.SourceTrianglePiece[s]]);
                if (hit.Found && !MutualClosest.AnotherPartIsNearer(sourceTree, hit.Point, targetTree.Normal(hit.Triangle), hit.Distance, tolerance,
                                                                   pieces?.SourceTrianglePiece, pieces?.SourcePiecesOfTarget[pieces.TargetTrianglePiece[hit.Triangle]]))
                    sourceHit[s] = hit.Triangle;
            });
            for (int t = 0; t < mt; t++) if (targetHit[t] >= 0) Add(targetHit[t], t);
            for (int s = 0; s < ms; s++) if (sourceHit[s] >= 0) Add(s, sourceHit[s]);

            // Uncovered target triangles: ring by ring from the covered ones, at most `rings` rings.
            var neighbours = MeshAdjacency.NeighbourLists(targetTriangles, targetValid);
            const int Covered = 0, Beyond = int.MaxValue;
            var ring = new int[mt];
            var frontier = new List<int>();
            for (int t = 0; t < mt; t++)
            {
                ring[t] = partner[t] != null ? Covered : Beyond;
                if (partner[t] != null) frontier.Add(t);
            }
            for (int r = 1; r <= rings && frontier.Count > 0; r++)
            {
                var next = new List<int>();
                foreach (int t in frontier)
                    foreach (int u in neighbours[t])
                    {
                        if (!targetValid[u] || (ring[u] != Beyond && ring[u] != r)) continue;
                        if (ring[u] == Beyond) { ring[u] = r; next.Add(u); }
                        foreach (int s in partner[t]) Add(s, u);
                    }
                frontier = next;
            }
            // A region the rings fill entirely (no triangle of it beyond them) is a hole: full weight.
            var full = new bool[mt];
            var seen = new bool[mt];
            var component = new List<int>();
            var stack = new Stack<int>();
            propagated = 0;
            for (int t = 0; t < mt; t++)
            {
                if (ring[t] == Covered || ring[t] == Beyond || seen[t]) continue;
                component.Clear();
                bool enclosed = true;
                seen[t] = true;
                stack.Push(t);
                while (stack.Count > 0)
                {
                    int u = stack.Pop();
                    component.Add(u);
                    foreach (int w in neighbours[u])
                    {
                        if (ring[w] == Covered || seen[w]) continue;
                        if (ring[w] == Beyond) { enclosed = false; continue; }
                        seen[w] = true;
                        stack.Push(w);
                    }
                }
                propagated += component.Count;
                if (enclosed) foreach (int u in component) full[u] = true;
            }

            var source = new List<int>(pairCount);
            var targetList = new List<int>(pairCount);
            var weight = new List<double>(pairCount);
            bool weighted = false;
            for (int t = 0; t < mt; t++)
            {
                if (partner[t] == null) continue;
                partner[t].Sort();
                double w = ring[t] == Covered || full[t] ? 1.0 : 1.0 - ring[t] / (rings + 1.0);
                if (w != 1) weighted = true;
                foreach (int s in partner[t]) { source.Add(s); targetList.Add(t); weight.Add(w); }
            }
            return new TriangleMap(source.ToArray(), targetList.ToArray(), weighted ? weight.ToArray() : null, ms, mt);
        }

        /// <summary>Each target vertex as a barycentric point of the deformed source surface
        /// (normals within 90° where possible).</summary>
        public static VertexCorrespondence Vertices(Vec3[] deformedSource, int[] sourceTriangles, bool[] sourceValid,
                                                    Vec3[] target, int[] targetTriangles, PieceMatching pieces,
                                                    TriangleTree sourceTree = null)
        {
            var tree = sourceTree ?? new TriangleTree(deformedSource, sourceTriangles, sourceValid);
            var normals = MeshAdjacency.VertexNormals(target, targetTriangles);
            int n = target.Length;
            var start = new int[n + 1];
            var vertex = new List<int>(3 * n);
            var weight = new List<double>(3 * n);
            var hits = new SurfacePoint[n];
            Parallel.For(0, n, new ParallelOptions { MaxDegreeOfParallelism = Environment.ProcessorCount }, v =>
            {
                var allowed = pieces?.SourcesForTargetVertex(v);
                if (allowed != null && System.Array.IndexOf(allowed, true) < 0) allowed = null; // no counterpart: the nearest transferred piece
                var hit = tree.Closest(target[v], normals[v], double.PositiveInfinity, pieces?.SourceTrianglePiece, allowed);
                if (!hit.Found) hit = tree.Closest(target[v], Vec3.Zero, double.PositiveInfinity, pieces?.SourceTrianglePiece, allowed);
                if (!hit.Found) hit = tree.Closest(target[v], Vec3.Zero);
                hits[v] = hit;
            });
            for (int v = 0; v < n; v++)
            {
                var hit = hits[v];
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
