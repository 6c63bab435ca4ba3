using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Landmarks;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// Suggested markers on targets made from the ICT Face Model (<see cref="SuggestCase"/>: the
    /// face re-tessellated, an identity mix re-tessellated, the face template onto the whole head;
    /// each in metres, Z-up and moved), with no clicks and with 5 clicked pairs, against the true
    /// landmarks; and the pose of one of them in every one of the 24 axis-aligned orientations.
    /// Skipped where ../shared/data is absent.
    /// </summary>
    [Category("ICT")]
    public class IctSuggestMarkersTests
    {
        /// <summary>The bounds, as fractions of the target's bounding-box diagonal and of the true landmarks' transfer error.</summary>
        const double MedianBound = 0.01, WorstBound = 0.04, TransferRatioBound = 1.25;

        static readonly string[] Clicks = { "eye_outer_R", "eye_outer_L", "nose_tip", "mouth_corner_R", "mouth_corner_L" };
        static readonly Dictionary<string, double> TrueError = new Dictionary<string, double>();

        static (double median, double worst) Distances(SuggestCase c, SuggestionResult s)
        {
            double diagonal = Bounds.Diagonal(c.Target);
            var d = s.Markers.Select((m, i) => (c.Target[m.Target] - c.Target[c.TrueTargets[i]]).Length / diagonal).ToList();
            foreach (var i in Enumerable.Range(0, d.Count).OrderByDescending(i => d[i]).Take(3))
                TestContext.WriteLine($"  {s.Markers[i].Name,-22} {100 * d[i]:F2}% of the diagonal (confidence {s.Markers[i].Confidence:F2})");
            var sorted = d.OrderBy(x => x).ToList();
            return (sorted[sorted.Count / 2], sorted.Last());
        }

        static void CheckBounds(SuggestCase c, SuggestionResult s)
        {
            TestContext.WriteLine($"{c.Name}: pose {s.Pose.Source}, residual {s.Pose.Residual:E2}, lead {s.Pose.Lead:F1}, ambiguous {s.Pose.Ambiguous}; " +
                                  string.Join(", ", s.Phases.Select(p => $"{p.Key} {p.Value:F2} s")));
            var (median, worst) = Distances(c, s);
            TestContext.WriteLine($"{c.Name}: suggested markers from the true landmarks: median {100 * median:F2}%, worst {100 * worst:F2}% of the diagonal");
            Assert.That(s.Markers.Select(m => m.Name), Is.EqualTo(c.Landmarks.Landmarks.Select(l => l.Name)));
            Assert.That(s.Markers.All(m => m.Confidence >= 0 && m.Confidence <= 1));
            Assert.That(median, Is.LessThan(MedianBound), "median");
            Assert.That(worst, Is.LessThan(WorstBound), "worst");

            double truth;
            lock (TrueError)
                if (!TrueError.TryGetValue(c.Name, out truth)) TrueError[c.Name] = truth = c.TransferError(c.TrueMarkers, out _);
            double ours = c.TransferError(s.ToMarkerSet(), out _);
            TestContext.WriteLine($"{c.Name}: transfer error (mean over shapes of the mean deviation ÷ largest displacement): " +
                                  $"true landmarks {100 * truth:F3}%, suggested {100 * ours:F3}% ({ours / truth:F2}×)");
            Assert.That(ours, Is.LessThan(TransferRatioBound * truth), "transfer through the suggested markers");
        }

        /// <summary>The identity mix meets the transfer bound because its unsure suggestions (the inner
        /// mouth corners, confidence 0.03-0.06) are not held (<see cref="CorrespondenceOptions.MinHeldConfidence"/>):
        /// held, they gave 1.27× with no clicks and 1.34× with five.</summary>
        [TestCase("face")]
        [TestCase("identity")]
        [TestCase("head")]
        public void WithNoClicks(string name)
        {
            var c = SuggestCase.Get(name);
            var s = MarkerSuggestion.Run(c.Source.Positions, c.Source.Triangles, c.Landmarks, c.Target, c.TargetTriangles);
            Assert.That(s.Pose.Ambiguous, Is.False);
            Assert.That(s.Pose.Lead, Is.GreaterThan(PoseSearch.TieMargin));
            CheckBounds(c, s);
        }

        [TestCase("face")]
        [TestCase("identity")]
        [TestCase("head")]
        public void WithFiveClickedPairs(string name)
        {
            var c = SuggestCase.Get(name);
            var index = Clicks.Select(n => c.Landmarks.Landmarks.FindIndex(l => l.Name == n)).ToList();
            Assert.That(index, Has.None.EqualTo(-1));
            var clicked = new MarkerSet(index.Select(i => new MarkerPair(c.Landmarks.Landmarks[i].Vertex, c.TrueTargets[i], c.Landmarks.Landmarks[i].Name)));
            var s = MarkerSuggestion.Run(c.Source.Positions, c.Source.Triangles, c.Landmarks, c.Target, c.TargetTriangles, clicked);
            Assert.That(s.Pose.Source, Is.EqualTo("clicked"));
            Assert.That(s.Markers.Where(m => m.Clicked).Select(m => m.Name), Is.EquivalentTo(Clicks), "the clicked pairs are kept as given");
            CheckBounds(c, s);
        }

        /// <summary>The re-tessellated face in each of the 24 axis-aligned orientations (and metres, moved): the pose search finds it.</summary>
        [Test]
        public void ThePoseIsFoundInEveryAxisAlignedOrientation()
        {
            var c = SuggestCase.Get("face");
            var rotations = PoseCandidates.AxisAligned();
            Assert.That(rotations, Has.Count.EqualTo(24));
            var failures = new List<string>();
            for (int k = 0; k < rotations.Count; k++)
            {
                var r = rotations[k];
                // Back from the fixture's frame to the ICT's (centimetres, Y-up), then into orientation k.
                var inverse = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0).Transpose();
                var target = c.Target.Select(p => 0.01 * (r * (inverse * (100 * (p - new Vec3(0.3, -0.2, 1.1)))) ) + new Vec3(-0.5, 0.25, 2)).ToArray();
                var tree = new TriangleTree(target, c.TargetTriangles);
                var pose = PoseSearch.Find(c.Source.Positions, c.Source.Triangles, target, tree, c.Landmarks);
                var error = pose.Transform.Rotation.Transpose() * r;
                double degrees = Math.Acos(Math.Max(-1, Math.Min(1, (error.M00 + error.M11 + error.M22 - 1) / 2))) * 180 / Math.PI;
                double diagonal = Bounds.Diagonal(target);
                double worst = c.Landmarks.Landmarks.Select((l, i) => (pose.Transform.Apply(c.Source.Positions[l.Vertex]) - target[c.TrueTargets[i]]).Length).Max() / diagonal;
                TestContext.WriteLine($"orientation {k + 1,2}: rotation off by {degrees:F3}°, scale {pose.Transform.Scale:G5}, worst landmark {100 * worst:F3}% of the diagonal, lead {pose.Lead:F1}, ambiguous {pose.Ambiguous}");
                if (!(degrees < 1 && Math.Abs(pose.Transform.Scale / 0.01 - 1) < 0.01 && worst < 0.01 && !pose.Ambiguous))
                    failures.Add($"orientation {k + 1}: {degrees:F2}° off, scale {pose.Transform.Scale:G4}, worst landmark {100 * worst:F2}%");
            }
            Assert.That(failures, Is.Empty);
        }
    }
}
