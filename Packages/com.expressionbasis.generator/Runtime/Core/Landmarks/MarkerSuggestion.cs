using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>One suggested marker: a landmark and its target vertex.</summary>
    public sealed class SuggestedMarker
    {
        public string Name { get; set; }
        public int Source { get; set; }
        public int Target { get; set; }
        public double Confidence { get; set; }
        public double FitDistance { get; set; }
        public double Gap { get; set; }
        /// <summary>A pair the user clicked (kept as given, confidence 1).</summary>
        public bool Clicked { get; set; }
    }

    public sealed class SuggestionResult
    {
        public PoseResult Pose { get; set; }
        /// <summary>The pose of the full fit: the last short fit's similarity to the template (<see cref="MarkerSuggestion.RePoseWeights"/>); null where it could not be fitted.</summary>
        public SimilarityTransform RePose { get; set; }
        /// <summary>In the landmarks' order.</summary>
        public List<SuggestedMarker> Markers { get; } = new List<SuggestedMarker>();
        /// <summary>Landmarks left out because a more confident one took the same target vertex.</summary>
        public List<SuggestedMarker> Dropped { get; } = new List<SuggestedMarker>();
        /// <summary>The template after the non-rigid fit, in the target's frame.</summary>
        public Vec3[] Fitted { get; set; }
        public List<CorrespondenceRound> Rounds { get; } = new List<CorrespondenceRound>();
        /// <summary>Seconds of each phase, in order.</summary>
        public List<KeyValuePair<string, double>> Phases { get; } = new List<KeyValuePair<string, double>>();

        public MarkerSet ToMarkerSet() => new MarkerSet(Markers.Select(m => new MarkerPair(m.Source, m.Target, m.Name, m.Confidence)));
    }

    /// <summary>
    /// Suggests every landmark's target vertex: the pose (found, <see cref="PoseSearch"/>, or set
    /// by a few clicked pairs), a non-rigid fit of the template onto the target (the
    /// correspondence solve with the landmarks' provisional targets only aligning and matching
    /// pieces, not held, save the pairs a user clicked, which are: a light pull towards the posed template (<see cref="CorrespondenceOptions.RestWeight"/>) for the first round,
    /// softer as the closest-point weights rise) — first short ones whose similarity to the
    /// template is the next one's pose (<see cref="RePoseWeights"/>) — then each landmark placed by
    /// its own neighbourhood's registration (<see cref="LandmarkNeighbourhoodFit"/>) and its vertex
    /// (<see cref="LandmarkTargets"/>).
    /// </summary>
    public static class MarkerSuggestion
    {
        /// <summary>The fit's schedule: closest-point weights rising slowly, most of them twice, so that
        /// the template settles at each stiffness before the next (with one round per weight, as the
        /// marker-held solve has, the identity mix's suggested markers gave a 3.5× worse transfer
        /// than the true landmarks; with these, 2.7×). It ends at 10, with 3 once: the rounds dropped
        /// (3 again, 10 again, 100, 1000) cost a numeric factorisation each and changed none of the
        /// measured figures (the tests' identity mix: worst marker 0.38% and 0.66% of the diagonal,
        /// transfer 1.27× and 1.68× the true landmarks' error, no clicks and five; the bench's median
        /// and worst marker); dropping the second 1 too, or ending at 3, did (1.28×), dropping
        /// 0.1 (1.44×).</summary>
        public static readonly double[] ClosestPointWeights = { 0.1, 0.3, 1, 1, 3, 10 };
        public const double RestWeight = 1e-3;
        /// <summary>The short fits' schedule; each one's similarity to the template (over the
        /// template it fitted) poses the next, and the last the full fit. A pose found by ICP with
        /// scale on the whole surface is biased where the target has other proportions than the
        /// template (2.2% too large on the ICT identity mix), and a fit keeps its pose's size along
        /// the surface (there the jaw line and brows about a target edge outwards), but moves
        /// part of the way towards the target's own: 1.6% after one short fit, 1.2% after two
        /// (the jaw line then lands on the true vertices). Two rounds each, not three (0.1, 1, 10): the
        /// same figures as above, two factorisations fewer (10 alone moved the bench's worst marker
        /// from 0.96% to 1.04% of the diagonal).</summary>
        public static readonly double[] RePoseWeights = { 0.1, 10 };
        public const int RePosePasses = 2;

        /// <summary>The fit's options: the correspondence solve's, markers not held.</summary>
        public static CorrespondenceOptions FitOptions() => new CorrespondenceOptions
        {
            Align = false, HoldMarkers = false, RestWeight = RestWeight,
            ClosestPointWeights = ClosestPointWeights,
        };

        public static SuggestionResult Run(Vec3[] source, int[] sourceTriangles, LandmarkSet landmarks, Vec3[] target, int[] targetTriangles,
                                           MarkerSet clicked = null, CancellationToken cancel = default)
        {
            var result = new SuggestionResult();
            var clock = Stopwatch.StartNew();
            void Phase(string name) { result.Phases.Add(new KeyValuePair<string, double>(name, clock.Elapsed.TotalSeconds)); clock.Restart(); }

            var tree = new TriangleTree(target, targetTriangles);
            Phase("target search tree");
            result.Pose = clicked != null && clicked.Pairs.Count > 0 ? FromClicks(source, target, clicked) : PoseSearch.Find(source, sourceTriangles, target, tree, landmarks);
            var pose = result.Pose.Transform;
            var posed = pose.Apply(source);
            Phase("pose");
            cancel.ThrowIfCancellationRequested();

            var finder = new LandmarkTargets(target, targetTriangles, tree);
            // The clicked pairs by their source vertex: held in every fit and kept as given.
            var byClick = new Dictionary<int, MarkerPair>();
            if (clicked != null) foreach (var p in clicked.Pairs) byClick[p.Source] = p;
            // Short fits first, each one's similarity to the template the next one's pose (see RePoseWeights).
            for (int pass = 0; pass < RePosePasses; pass++)
            {
                var first = Fit(source, posed, sourceTriangles, landmarks, target, targetTriangles, tree, finder, RePoseWeights, clicked, byClick, false, cancel); // its rounds are not reported: not measured
                var inFirst = VerticesIn(source.Length, sourceTriangles, first.Use);
                var fitVertices = Enumerable.Range(0, source.Length).Where(v => inFirst[v]).ToList();
                if (fitVertices.Count < 4) break;
                var repose = SimilarityTransform.Fit(fitVertices.Select(v => source[v]).ToList(), fitVertices.Select(v => first.Result.Deformed[v]).ToList());
                if (!(repose.Scale > 0) || !repose.Translation.IsFinite) break;
                posed = repose.Apply(source);
                result.RePose = repose;
            }
            Phase("re-pose fits");
            var full = Fit(source, posed, sourceTriangles, landmarks, target, targetTriangles, tree, finder, ClosestPointWeights, clicked, byClick, true, cancel);
            var fit = full.Result;
            var pieces = full.Pieces;
            result.Fitted = fit.Deformed;
            result.Rounds.AddRange(fit.Rounds);
            Phase("non-rigid fit");

            var placed = LandmarkNeighbourhoodFit.Place(posed, MeshAdjacency.VertexNormals(posed, sourceTriangles), fit.Deformed,
                                                        VerticesIn(source.Length, sourceTriangles, full.Use), landmarks, tree, Bounds.Diagonal(target));
            var normals = MeshAdjacency.VertexNormals(fit.Deformed, sourceTriangles);
            for (int index = 0; index < landmarks.Landmarks.Count; index++)
            {
                var l = landmarks.Landmarks[index];
                if (byClick.TryGetValue(l.Vertex, out var click))
                {
                    result.Markers.Add(new SuggestedMarker { Name = l.Name, Source = l.Vertex, Target = click.Target, Confidence = 1, Clicked = true });
                    continue;
                }
                var t = finder.Find(placed[index], normals[l.Vertex], pieces.TargetTrianglePiece, pieces.AllowedFor(l.Vertex));
                result.Markers.Add(new SuggestedMarker { Name = l.Name, Source = l.Vertex, Target = t.Vertex, Confidence = t.Confidence, FitDistance = t.FitDistance, Gap = t.Gap });
            }
            DropSharedTargets(result);
            Phase("landmark targets");
            return result;
        }

        /// <summary>The non-rigid fit from <paramref name="posed"/> with the closest-point weights <paramref name="weights"/>,
        /// on the template triangles near the target, and the target pieces the provisional markers vote for.</summary>
        sealed class FitRun
        {
            public CorrespondenceSolver.Result Result;
            /// <summary>The template triangles fitted.</summary>
            public bool[] Use;
            public TargetPieceVote Pieces;
        }

        static FitRun Fit(Vec3[] source, Vec3[] posed, int[] sourceTriangles, LandmarkSet landmarks,
            Vec3[] target, int[] targetTriangles, TriangleTree tree, LandmarkTargets finder, double[] weights, MarkerSet clicked, Dictionary<int, MarkerPair> byClick, bool measure, CancellationToken cancel)
        {
            var posedNormals = MeshAdjacency.VertexNormals(posed, sourceTriangles);
            var provisional = new MarkerSet(landmarks.Landmarks.Select(l => byClick.TryGetValue(l.Vertex, out var click)
                ? new MarkerPair(l.Vertex, click.Target, l.Name)
                : new MarkerPair(l.Vertex, finder.Find(posed[l.Vertex], posedNormals[l.Vertex], null, null).Vertex, l.Name)));
            var pieces = new TargetPieceVote(source.Length, sourceTriangles, target.Length, targetTriangles, provisional);
            var options = FitOptions();
            options.ClosestPointWeights = weights;
            options.MeasureDistances = measure;
            // What the user clicked is trusted: held where it was put (the provisional ones only align and match pieces).
            if (clicked != null && clicked.Pairs.Count > 0) options.AlsoHeld = clicked;
            var use = MeshCorrespondence.MarkedTriangles(posed, sourceTriangles, provisional);
            var near = FitRegion.NearTarget(posed, sourceTriangles, tree, options.MaxDistance * Bounds.Diagonal(target));
            for (int t = 0; t < use.Length; t++) use[t] &= near[t];
            var fit = CorrespondenceSolver.Deform(posed, sourceTriangles, target, targetTriangles, provisional, options, null, cancel, use, tree);
            return new FitRun { Result = fit, Use = use, Pieces = pieces };
        }

        static bool[] VerticesIn(int n, int[] triangles, bool[] use)
        {
            var inside = new bool[n];
            for (int t = 0; t < use.Length; t++)
                if (use[t]) for (int k = 0; k < 3; k++) inside[triangles[3 * t + k]] = true;
            return inside;
        }

        /// <summary>
        /// A target vertex is marked once (the marker file's rule): where two landmarks land on the
        /// same target vertex (two landmarks closer together than the target's edges, as a
        /// coarse target gives), the more confident keeps it (a clicked pair first) and the other
        /// is left out, named in <see cref="SuggestionResult.Dropped"/>.
        /// </summary>
        static void DropSharedTargets(SuggestionResult result)
        {
            var owner = new Dictionary<int, SuggestedMarker>();
            foreach (var m in result.Markers)
            {
                if (!owner.TryGetValue(m.Target, out var other)) { owner[m.Target] = m; continue; }
                bool better = m.Clicked && !other.Clicked || m.Clicked == other.Clicked && m.Confidence > other.Confidence;
                if (better) owner[m.Target] = m;
            }
            foreach (var m in result.Markers)
                if (owner[m.Target] != m) result.Dropped.Add(m);
            result.Markers.RemoveAll(m => owner[m.Target] != m);
        }

        /// <summary>The pose from 3 to 10 clicked pairs (the similarity fitted to them).</summary>
        static PoseResult FromClicks(Vec3[] source, Vec3[] target, MarkerSet clicked)
        {
            var t = SimilarityTransform.Fit(clicked.Pairs.Select(p => source[p.Source]).ToList(), clicked.Pairs.Select(p => target[p.Target]).ToList());
            double size = t.Scale * Bounds.Diagonal(source);
            return new PoseResult { Transform = t, Residual = t.RmsError / Math.Max(size, double.Epsilon), Lead = double.PositiveInfinity, Source = "clicked" };
        }
    }
}
