using System.Collections.Generic;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// Each landmark placed by its own neighbourhood: the posed template's vertices around the
    /// landmark registered onto the target by ICP with scale (<see cref="ScaledIcp"/>), from coarse
    /// to fine (<see cref="Radii"/>), the first starting where the non-rigid fit moved the
    /// landmark (the template's size and orientation), each next from the last; the landmark goes
    /// where the finest registration takes it. Why: the non-rigid fit keeps the template's
    /// proportions along the surface (its smoothness is the same for any uniform size), so a
    /// feature of other proportions than the whole face (a narrower mouth, eyes closer together) is
    /// fitted about a target edge off; a neighbourhood's own rigid shape, with its curvature (the
    /// mouth, a lip's contour, an eye's corner), finds the feature's place and size, the wide
    /// neighbourhood the feature's, the narrow one the landmark's.
    /// </summary>
    public static class LandmarkNeighbourhoodFit
    {
        /// <summary>Neighbourhood radii ÷ the target's diagonal, coarse to fine: on a face, the
        /// mouth or an eye with its surroundings, then the feature, then the landmark's own patch.</summary>
        public static readonly double[] Radii = { 0.2, 0.1, 0.04 };
        const int Rounds = 10, MinimumPatch = 8, MaximumPatch = 800;

        /// <summary>The landmarks' refined positions in the target's frame, in <paramref name="landmarks"/>' order
        /// (the fitted position where a neighbourhood has too few vertices, the ICP fails, or it wanders
        /// farther than the widest radius from the fitted position).</summary>
        public static Vec3[] Place(Vec3[] posed, Vec3[] posedNormals, Vec3[] fitted, bool[] inFit, LandmarkSet landmarks,
                                   TriangleTree target, double targetDiagonal)
        {
            var placed = new Vec3[landmarks.Landmarks.Count];
            Parallel.For(0, placed.Length, new ParallelOptions { MaxDegreeOfParallelism = System.Environment.ProcessorCount }, i =>
            {
                int l = landmarks.Landmarks[i].Vertex;
                placed[i] = fitted[l];
                var transform = new SimilarityTransform(1, Mat3.Identity, fitted[l] - posed[l]);
                // Each vertex's last triangle, so that a finer neighbourhood's first queries start where the coarser one's ended.
                var lastTriangle = new Dictionary<int, int>();
                foreach (double r in Radii)
                {
                    double radius = r * targetDiagonal, radius2 = radius * radius;
                    // A plain loop, not LINQ, over every vertex for every landmark and radius (a weaker JIT, Mono's, keeps up).
                    var within = new List<int>();
                    for (int v = 0; v < posed.Length; v++)
                        if (inFit[v] && posedNormals[v].LengthSquared > 0 && (posed[v] - posed[l]).LengthSquared < radius2) within.Add(v);
                    if (within.Count < MinimumPatch) return;
                    // At most about MaximumPatch of them, spread over the index order (as the pose search samples): the wide neighbourhoods hold thousands.
                    int step = System.Math.Max(1, within.Count / MaximumPatch);
                    var points = new List<Vec3>();
                    var normals = new List<Vec3>();
                    var vertices = new List<int>();
                    for (int k = 0; k < within.Count; k += step)
                    {
                        points.Add(posed[within[k]]);
                        normals.Add(posedNormals[within[k]]);
                        vertices.Add(within[k]);
                    }
                    var hints = new int[vertices.Count];
                    for (int k = 0; k < hints.Length; k++) hints[k] = lastTriangle.TryGetValue(vertices[k], out int t) ? t : -1;
                    // Only the transform is kept (no residual after the last refit), and the landmarks already run side by side.
                    var icp = ScaledIcp.Run(points, normals, Bounds.Diagonal(points), target, transform, Rounds, finalResidual: false, parallel: false, hints: hints);
                    for (int k = 0; k < vertices.Count; k++) lastTriangle[vertices[k]] = hints[k];
                    if (!(icp.Residual < double.PositiveInfinity) || !(icp.Transform.Scale > 0) || !icp.Transform.Translation.IsFinite) return;
                    transform = icp.Transform;
                }
                var moved = transform.Apply(posed[l]);
                // A registration that wandered off (a patch sliding along a smooth surface) is not trusted.
                if (moved.IsFinite && (moved - fitted[l]).Length < Radii[0] * targetDiagonal) placed[i] = moved;
            });
            return placed;
        }
    }
}
