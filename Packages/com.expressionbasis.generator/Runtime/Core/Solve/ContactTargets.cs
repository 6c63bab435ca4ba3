using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Where closure's source vertices sit on the target (<see cref="Closure"/>): each source
    /// vertex of a contact pair as a barycentric point of one target triangle, the surface point
    /// nearest to it on the fitted source (<see cref="TransferInput.DeformedSource"/>) among
    /// triangles facing its way. Only among the target triangles that M pairs with the source
    /// triangles around the vertex, and those sharing a corner with them: that keeps a lid's
    /// vertex on its own lid where the other lies close, and the search tree spans a few hundred
    /// triangles near the contacts instead of the whole target (issue 8's speed goal); a vertex
    /// with no such triangle falls back to the whole target. With the same topology, the vertex itself.
    /// </summary>
    public static class ContactTargets
    {
        /// <summary>The target point of each of <paramref name="vertices"/> (v: target vertices,
        /// w: their weights; null where none was found).</summary>
        public static Dictionary<int, (int[] v, double[] w)> Find(TransferInput input, SimilarityTransform align, bool[] usedTargetTriangle, ICollection<int> vertices)
        {
            var result = new Dictionary<int, (int[] v, double[] w)>(vertices.Count);
            if (vertices.Count == 0) return result;
            if (input.Map == null)
            {
                foreach (int s in vertices) result[s] = (new[] { s }, new[] { 1.0 });
                return result;
            }
            var source = input.SourceNeutral;
            var st = input.SourceTriangles;
            var tt = input.TargetTriangles;
            var target = input.TargetNeutral;
            int targetTriangles = tt.Length / 3;
            var wanted = new bool[source.Length];
            foreach (int s in vertices) wanted[s] = true;

            // The target triangles M pairs with a source triangle around a wanted vertex, grown
            // by the triangles sharing a corner with them.
            var near = new bool[targetTriangles];
            var map = input.Map;
            for (int i = 0; i < map.Count; i++)
            {
                int s = map.Source[i];
                if (map.Weight[i] > 0 && (wanted[st[3 * s]] || wanted[st[3 * s + 1]] || wanted[st[3 * s + 2]])) near[map.Target[i]] = true;
            }
            var cornerNear = new bool[target.Length];
            for (int t = 0; t < targetTriangles; t++)
                if (near[t]) cornerNear[tt[3 * t]] = cornerNear[tt[3 * t + 1]] = cornerNear[tt[3 * t + 2]] = true;
            for (int t = 0; t < targetTriangles; t++)
                near[t] = usedTargetTriangle[t] && (near[t] || cornerNear[tt[3 * t]] || cornerNear[tt[3 * t + 1]] || cornerNear[tt[3 * t + 2]]);

            var fitted = input.DeformedSource ?? align.Apply(source);
            // Area-weighted normals on the fitted source (as MeshAdjacency.VertexNormals), of the
            // wanted vertices only.
            var normals = new Dictionary<int, Vec3>(vertices.Count);
            foreach (int s in vertices) normals[s] = Vec3.Zero;
            for (int t = 0; t + 2 < st.Length; t += 3)
            {
                int a = st[t], b = st[t + 1], c = st[t + 2];
                if (!wanted[a] && !wanted[b] && !wanted[c]) continue;
                var f = Vec3.Cross(fitted[b] - fitted[a], fitted[c] - fitted[a]);
                if (wanted[a]) normals[a] += f;
                if (wanted[b]) normals[b] += f;
                if (wanted[c]) normals[c] += f;
            }
            var tree = new TriangleTree(target, tt, near);
            TriangleTree whole = null;
            foreach (int s in vertices)
            {
                var normal = normals[s].Normalized();
                var hit = tree.Closest(fitted[s], normal);
                if (!hit.Found) hit = tree.Closest(fitted[s], Vec3.Zero);
                if (!hit.Found)
                {
                    whole ??= new TriangleTree(target, tt, usedTargetTriangle);
                    hit = whole.Closest(fitted[s], normal);
                    if (!hit.Found) hit = whole.Closest(fitted[s], Vec3.Zero);
                }
                result[s] = hit.Found
                    ? (new[] { tt[3 * hit.Triangle], tt[3 * hit.Triangle + 1], tt[3 * hit.Triangle + 2] }, new[] { hit.U, hit.V, hit.W })
                    : (null, null);
            }
            return result;
        }
    }
}
