using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Landmarks;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>The marker suggestion on the procedural head (no shared data needed): the template's
    /// grid points that the other tessellation shares are the landmarks; the target is that
    /// tessellation turned Z-up, in metres and moved.</summary>
    public class SyntheticSuggestTests
    {
        static Vec3 Frame(Vec3 p) => 0.01 * (new Mat3(0, 0, 1, 1, 0, 0, 0, 1, 0) * p) + new Vec3(2, -1, 0.5);

        [Test]
        public void PoseAndMarkersAreFoundOnAnotherTessellationInAnotherFrame()
        {
            var source = Procedural.SourceNeutral();
            var other = Samples.SampleHead.Neutral(Procedural.OtherTessellation, "other");
            var target = other.Positions.Select(Frame).ToArray();
            var truth = Procedural.OtherTessellationMarkers();
            var landmarks = new LandmarkSet(truth.Pairs.Select((p, i) => new Landmark("point " + i, p.Source)));

            var s = MarkerSuggestion.Run(source.Positions, source.Triangles, landmarks, target, other.Triangles);
            var (degrees, _) = new SimilarityTransform(1, s.Pose.Transform.Rotation.Transpose() * new Mat3(0, 0, 1, 1, 0, 0, 0, 1, 0), Vec3.Zero).AxisAngle();
            TestContext.WriteLine($"pose: {degrees:F3}° off, scale {s.Pose.Transform.Scale:G5}, residual {s.Pose.Residual:E2}, lead {s.Pose.Lead:F1}, ambiguous {s.Pose.Ambiguous}");
            Assert.That(degrees, Is.LessThan(1));
            Assert.That(s.Pose.Transform.Scale, Is.EqualTo(0.01).Within(1e-4));
            double diagonal = Bounds.Diagonal(target);
            var d = s.Markers.Select((m, i) => (target[m.Target] - target[truth.Pairs[i].Target]).Length / diagonal).OrderBy(x => x).ToList();
            TestContext.WriteLine($"suggested markers from the truth: median {100 * d[d.Count / 2]:F3}%, worst {100 * d.Last():F3}% of the diagonal");
            Assert.That(d[d.Count / 2], Is.LessThan(0.01));
            Assert.That(d.Last(), Is.LessThan(0.04));
            Assert.That(s.ToMarkerSet().Pairs.All(p => p.Confidence >= 0 && p.Confidence <= 1 && p.Name.StartsWith("point ")));
        }

        [Test]
        public void TwoLandmarksOnOneTargetVertexKeepTheMoreConfidentAndTheFileReadsBack()
        {
            // Two names on one template vertex (as two landmarks closer than the target's edges
            // end up): they land on one target vertex, which a marker file may name only once.
            var source = Procedural.SourceNeutral();
            var other = Samples.SampleHead.Neutral(Procedural.OtherTessellation, "other");
            var target = other.Positions.Select(Frame).ToArray();
            var truth = Procedural.OtherTessellationMarkers();
            var landmarks = new LandmarkSet(truth.Pairs.Select((p, i) => new Landmark("point " + i, p.Source)));
            foreach (int i in new[] { 3, 17, 30 }) landmarks.Landmarks.Add(new Landmark("again " + i, truth.Pairs[i].Source));
            var s = MarkerSuggestion.Run(source.Positions, source.Triangles, landmarks, target, other.Triangles);
            TestContext.WriteLine($"{landmarks.Landmarks.Count} landmarks: {s.Markers.Count} markers, {s.Dropped.Count} left out");
            Assert.That(s.Dropped.Select(m => m.Name), Is.EquivalentTo(new[] { "again 3", "again 17", "again 30" }));
            Assert.That(s.Markers.Count + s.Dropped.Count, Is.EqualTo(landmarks.Landmarks.Count));
            Assert.That(s.Markers.Select(m => m.Target).Distinct().Count(), Is.EqualTo(s.Markers.Count));
            foreach (var d in s.Dropped)
                Assert.That(s.Markers.Single(m => m.Target == d.Target).Confidence, Is.GreaterThanOrEqualTo(d.Confidence));
            var back = MarkerSet.Parse(s.ToMarkerSet().ToJson(), "suggested.json");
            Assert.That(back.Pairs.Count, Is.EqualTo(s.Markers.Count));
        }

        [Test]
        public void ThreeClickedPairsSetThePoseAndAreKept()
        {
            var source = Procedural.SourceNeutral();
            var other = Samples.SampleHead.Neutral(Procedural.OtherTessellation, "other");
            var target = other.Positions.Select(Frame).ToArray();
            var truth = Procedural.OtherTessellationMarkers();
            var landmarks = new LandmarkSet(truth.Pairs.Select((p, i) => new Landmark("point " + i, p.Source)));
            var clicked = new MarkerSet(new[] { truth.Pairs[0], truth.Pairs[20], truth.Pairs[45] });
            var s = MarkerSuggestion.Run(source.Positions, source.Triangles, landmarks, target, other.Triangles, clicked);
            Assert.That(s.Pose.Source, Is.EqualTo("clicked"));
            Assert.That(s.Pose.Transform.Scale, Is.EqualTo(0.01).Within(1e-6));
            Assert.That(s.Markers.Count(m => m.Clicked), Is.EqualTo(3));
            Assert.That(s.Markers[20].Target, Is.EqualTo(truth.Pairs[20].Target));
            // Held in the fit, not only kept: the fitted template passes through each clicked target vertex.
            foreach (var p in clicked.Pairs)
                Assert.That((s.Fitted[p.Source] - target[p.Target]).Length, Is.LessThan(1e-12 * Geometry.Bounds.Diagonal(target)), $"clicked pair {p.Source}");
        }
    }
}
