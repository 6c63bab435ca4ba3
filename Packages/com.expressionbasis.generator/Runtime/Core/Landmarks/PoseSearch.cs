using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>One starting rotation of the pose search and where ICP took it.</summary>
    public sealed class PoseCandidate
    {
        public string Label { get; set; }
        public SimilarityTransform Transform { get; set; }
        public double Residual { get; set; }
        /// <summary><see cref="SymmetryScore"/> of the pose, for the leaders only (else NaN).</summary>
        public double Symmetry { get; set; } = double.NaN;
    }

    /// <summary>The pose found: the best candidate, and how far ahead of the next distinct one it is.</summary>
    public sealed class PoseResult
    {
        public SimilarityTransform Transform { get; set; }
        public double Residual { get; set; }
        /// <summary>The next distinct pose's residual ÷ the best's (∞ when every start reached the same pose).</summary>
        public double Lead { get; set; }
        /// <summary>Whether the symmetry decided between poses of about the same residual.</summary>
        public bool DecidedBySymmetry { get; set; }
        /// <summary>Neither the residual nor the symmetry sets the best pose clearly apart: check it, or click a few markers.</summary>
        public bool Ambiguous { get; set; }
        /// <summary>Distinct poses reached, best first.</summary>
        public List<PoseCandidate> Candidates { get; } = new List<PoseCandidate>();
        public string Source { get; set; } = "automatic";
    }

    /// <summary>
    /// The similarity from the template to a target in any place, unit and orientation, with no
    /// clicks: from each starting rotation (<see cref="PoseCandidates"/>), the scale from the
    /// extents and the centroids matched, ICP with scale on samples of the whole surface
    /// (<see cref="ScaledIcp"/>); the distinct poses reached are ranked by the robust residual, and
    /// those within <see cref="TieMargin"/> of the best by the left/right symmetry.
    /// </summary>
    public static class PoseSearch
    {
        /// <summary>Poses whose residuals are within this factor are a tie, which the symmetry breaks.</summary>
        public const double TieMargin = 1.15;
        /// <summary>A symmetry lead under this factor leaves a tie undecided: the pose is ambiguous.</summary>
        public const double SymmetryMargin = 1.25;
        /// <summary>The search's effort, in closest-point queries: every start gets a few rounds on a
        /// small sample (most starts are plainly wrong after that), the few best distinct ones more
        /// rounds on a larger one (to rank them), and only the chosen pose the most samples (to
        /// settle it; the non-rigid fit refines it anyway). About 25,000 + 3 × 6,000 + at most 10,000 queries
        /// in all, where one ICP at full resolution from each start would be millions.</summary>
        const int CoarseSamples = 150, CoarseRounds = 6, FineSamples = 500, FineRounds = 12, Finalists = 3,
                  WinnerSamples = 1000, WinnerRounds = 10;

        public static PoseResult Find(Vec3[] source, int[] sourceTriangles, Vec3[] target, TriangleTree targetTree, LandmarkSet landmarks)
        {
            var normals = MeshAdjacency.VertexNormals(source, sourceTriangles);
            var onSurface = Used(source.Length, sourceTriangles, normals);
            var coarse = Samples(source, normals, onSurface, CoarseSamples);
            var fine = Samples(source, normals, onSurface, FineSamples);
            var winner = Samples(source, normals, onSurface, WinnerSamples);
            double sourceDiagonal = Bounds.Diagonal(fine.points);
            double targetDiagonal = Bounds.Diagonal(target);
            var sourceCentre = Centroid(fine.points);
            var targetCentre = Centroid(target);
            double scale = targetDiagonal / Math.Max(sourceDiagonal, double.Epsilon);

            var starts = PoseCandidates.AxisAligned().Select((r, i) => ("axis-aligned " + (i + 1), r))
                .Concat(PoseCandidates.PrincipalAxes(fine.points, target).Select((r, i) => ("principal axes " + (i + 1), r))).ToList();
            var coarseResults = new ScaledIcp.Result[starts.Count];
            System.Threading.Tasks.Parallel.For(0, starts.Count, i =>
            {
                var r = starts[i].Item2;
                var start = new SimilarityTransform(scale, r, targetCentre - scale * (r * sourceCentre));
                // Each start's queries on its own thread: the starts already run side by side (a parallel loop of 150 queries inside one costs more than it gains).
                coarseResults[i] = ScaledIcp.Run(coarse.points, coarse.normals, sourceDiagonal, targetTree, start, CoarseRounds, parallel: false);
            });
            var order = Enumerable.Range(0, starts.Count).Where(i => coarseResults[i].Residual < double.PositiveInfinity)
                                  .OrderBy(i => coarseResults[i].Residual).ToList();
            var leaders = new List<int>();
            foreach (int i in order)
            {
                if (leaders.Any(j => Same(coarseResults[i].Transform, coarseResults[j].Transform, targetDiagonal))) continue;
                leaders.Add(i);
                if (leaders.Count == Finalists) break;
            }
            var refined = new PoseCandidate[leaders.Count];
            System.Threading.Tasks.Parallel.For(0, leaders.Count, k =>
            {
                var r = ScaledIcp.Run(fine.points, fine.normals, sourceDiagonal, targetTree, coarseResults[leaders[k]].Transform, FineRounds, parallel: leaders.Count < 2);
                refined[k] = new PoseCandidate { Label = starts[leaders[k]].Item1, Transform = r.Transform, Residual = r.Residual };
            });
            var distinct = new List<PoseCandidate>();
            foreach (var c in refined.OrderBy(c => c.Residual))
                if (!distinct.Any(d => Same(c.Transform, d.Transform, targetDiagonal))) distinct.Add(c);
            if (distinct.Count == 0) throw new InvalidOperationException("the pose search found no pose: the target's surface is empty or degenerate");

            var result = new PoseResult();
            var tied = distinct.Where(c => c.Residual <= TieMargin * distinct[0].Residual).ToList();
            var best = distinct[0];
            var symmetry = new SymmetryScore(source, landmarks);
            if (tied.Count > 1 && symmetry.Available)
            {
                foreach (var c in tied) c.Symmetry = symmetry.Of(c.Transform, coarse.points, sourceDiagonal, targetTree);
                var bySymmetry = tied.OrderBy(c => c.Symmetry).ToList();
                best = bySymmetry[0];
                result.DecidedBySymmetry = best != distinct[0];
                result.Ambiguous = !(bySymmetry[1].Symmetry > SymmetryMargin * bySymmetry[0].Symmetry);
            }
            else result.Ambiguous = tied.Count > 1;
            result.Candidates.Add(best);
            result.Candidates.AddRange(distinct.Where(c => c != best));
            var settled = ScaledIcp.Run(winner.points, winner.normals, sourceDiagonal, targetTree, best.Transform, WinnerRounds);
            result.Transform = settled.Transform;
            result.Residual = best.Residual; // at the finalists' sample size, so that the lead compares like with like
            result.Lead = result.Candidates.Count > 1 ? result.Candidates[1].Residual / Math.Max(best.Residual, double.Epsilon) : double.PositiveInfinity;
            return result;
        }

        /// <summary>The same pose: rotations within 10°, scales within 5%, translations within 2% of the target's diagonal.</summary>
        static bool Same(SimilarityTransform a, SimilarityTransform b, double diagonal)
        {
            var r = a.Rotation.Transpose() * b.Rotation;
            double cos = Math.Max(-1, Math.Min(1, (r.M00 + r.M11 + r.M22 - 1) / 2));
            return Math.Acos(cos) < 10 * Math.PI / 180 && Math.Abs(a.Scale / b.Scale - 1) < 0.05
                && (a.Translation - b.Translation).Length < 0.02 * diagonal;
        }

        static bool[] Used(int n, int[] tri, Vec3[] normals)
        {
            var used = new bool[n];
            foreach (int v in tri) used[v] = true;
            for (int v = 0; v < n; v++) used[v] &= normals[v].LengthSquared > 0;
            return used;
        }

        /// <summary>About <paramref name="count"/> vertices, evenly spread over the index order (a mesh's
        /// order follows its surface well enough for a pose), with their normals.</summary>
        static (Vec3[] points, Vec3[] normals) Samples(Vec3[] p, Vec3[] normals, bool[] used, int count)
        {
            var index = Enumerable.Range(0, p.Length).Where(v => used[v]).ToList();
            int step = Math.Max(1, index.Count / count);
            var chosen = index.Where((v, i) => i % step == 0).ToList();
            return (chosen.Select(v => p[v]).ToArray(), chosen.Select(v => normals[v]).ToArray());
        }

        static Vec3 Centroid(IReadOnlyList<Vec3> p)
        {
            var c = Vec3.Zero;
            foreach (var v in p) c += v;
            return p.Count > 0 ? c / p.Count : c;
        }
    }
}
