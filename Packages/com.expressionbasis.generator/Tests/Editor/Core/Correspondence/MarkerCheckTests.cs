using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// A different-topology case made by the project's own code, so that it always runs: the
    /// sample's source head (48 × 64 quads) onto the sample's target head (other proportions) at
    /// 40 × 56 quads, its quads split the other way and its vertices renumbered (seeded, so that
    /// index ± 1 is not a neighbour, as in a mesh from another tool), moved into metres, Z-up,
    /// elsewhere. The markers are the grid markers of the different-topology tests, named.
    /// </summary>
    public sealed class SyntheticMarkerCase
    {
        public ObjMesh Source;
        /// <summary>The target as an OBJ (positions already moved).</summary>
        public ObjMesh Target;
        public MarkerSet Good;
        /// <summary>Pair i's left/right counterpart (itself on the midline).</summary>
        public int[] Mirror;

        /// <summary><paramref name="stretchX"/> widens the target beyond what a similarity can
        /// absorb (a legitimately loose fit).</summary>
        public static SyntheticMarkerCase Build(double stretchX = 1)
        {
            var source = Procedural.SourceNeutral();
            var head = SampleHead.Neutral(SampleHead.TargetProportions.WithResolution(40, 56, 8, 12), "target");
            var renumbered = IctFace.Retessellate(head, 11, out var permutation);
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            var moved = renumbered.Positions.Select(p => 0.01 * (rx * new Vec3(stretchX * p.X, p.Y, p.Z)) + new Vec3(0.5, 1.5, -0.25)).ToArray();
            var grid = Procedural.OtherTessellationMarkers();
            var good = new MarkerSet();
            for (int i = 0; i < grid.Pairs.Count; i++)
                good.Pairs.Add(new MarkerPair(grid.Pairs[i].Source, permutation[grid.Pairs[i].Target], Name(i)));
            // Rings k = 1..7 × segments j = 0..7 (azimuth 2πj/8 from the front, +x at j = 2: the
            // character's left); then each eye's pupil and back, right eye (x < 0) first.
            var mirror = new int[grid.Pairs.Count];
            for (int k = 0; k < 7; k++)
                for (int j = 0; j < 8; j++) mirror[8 * k + j] = 8 * k + (8 - j) % 8;
            mirror[56] = 58; mirror[57] = 59; mirror[58] = 56; mirror[59] = 57;
            return new SyntheticMarkerCase { Source = source, Target = renumbered.WithPositions(moved), Good = good, Mirror = mirror };
        }

        static string Name(int i)
        {
            if (i >= 56) return new[] { "pupil_R", "eye back_R", "pupil_L", "eye back_L" }[i - 56];
            int k = i / 8 + 1, j = i % 8;
            return $"ring {k} " + (j == 0 ? "front" : j == 4 ? "back" : j < 4 ? $"side {j}_L" : $"side {8 - j}_R");
        }

        /// <summary>Every marker's target is its left/right counterpart's (the *_L and *_R targets swapped).</summary>
        public MarkerSet Swapped() => new MarkerSet(Good.Pairs.Select((p, i) => new MarkerPair(p.Source, Good.Pairs[Mirror[i]].Target, p.Name)));

        /// <summary>Every index written 1-based (+1 on both sides); <paramref name="keepLast"/> false
        /// drops the pair on the source's last vertex (1-based, it is out of range).</summary>
        public MarkerSet OneBased(bool keepLast = false) => new MarkerSet(Good.Pairs
            .Where(p => keepLast || p.Source + 1 < Source.VertexCount)
            .Select(p => new MarkerPair(p.Source + 1, p.Target + 1, p.Name)));

        public MarkerCheck Check(MarkerSet m) => MarkerCheck.Run(Source.Positions, Target.Positions, m, "m.json");
    }

    /// <summary>The markers' residual after their similarity alignment: warned above 4% of the
    /// target's diagonal (RMS), refused above 10%, swapped and 1-based markers recognised.</summary>
    public class MarkerCheckTests
    {
        static SyntheticMarkerCase _case;
        static SyntheticMarkerCase Case => _case ??= SyntheticMarkerCase.Build();

        static void Print(string what, MarkerCheck c) =>
            TestContext.WriteLine($"{what,-10} RMS {100 * c.Rms:F3}%  mirrored {100 * c.MirroredRms:F3}%  shifted ({c.ShiftedSide}) {100 * c.ShiftedRms:F3}%  worst pair {c.Worst[0] + 1} {100 * c.Residuals[c.Worst[0]]:F2}% of the diagonal");

        [Test]
        public void GoodMarkersOnAHeadOfOtherProportionsPassWithoutAWarning()
        {
            var c = Case.Check(Case.Good);
            Print("good", c);
            // Measured 3.71%: the two heads differ in width, height, depth, nose, brow, cheeks, jaw
            // and chin, which no similarity absorbs; below the 4% warning.
            Assert.That(c.Rms, Is.LessThan(MarkerCheck.WarnRms));
            Assert.That(c.Diagnoses, Is.Empty);
            Assert.That(c.Enforce(accept: false).Warnings, Is.Empty);
        }

        [Test]
        public void MarkersSwappedLeftRightAreRefusedAsSwapped()
        {
            var c = Case.Check(Case.Swapped());
            Print("swapped", c);
            Assert.That(c.Rms, Is.GreaterThan(MarkerCheck.RefuseRms), "measured 23.9%");
            Assert.That(c.LooksMirrored, Is.True);
            Assert.That(c.LooksOneBased, Is.False);
            var e = Assert.Throws<MarkerException>(() => c.Enforce(accept: false));
            TestContext.WriteLine(e.Message);
            Assert.That(e.Message, Does.StartWith("m.json: the markers do not fit the target"));
            Assert.That(e.Message, Does.Contain("swapped left/right").And.Contain("mirrored fit matches").And.Contain("*_L markers"));
            Assert.That(e.Message, Does.Not.Contain("1-based"));
            Assert.That(e.Message, Does.Contain("of the target's bounding-box diagonal (RMS"));
            Assert.That(e.Message, Does.Contain("--accept-markers").And.Contain("Accept markers with a large residual"));
            // The worst pair by number, name, indices and residual.
            int w = c.Worst[0];
            var p = Case.Swapped().Pairs[w];
            Assert.That(e.Message, Does.Contain($"Worst pairs: pair {w + 1} (\"{p.Name}\"): source {p.Source} → target {p.Target}, "));
            Assert.That(c.Worst, Has.Length.EqualTo(MarkerCheck.WorstCount));
            Assert.That(c.Worst.Select(i => c.Residuals[i]), Is.Ordered.Descending);
        }

        [Test]
        public void OneBasedMarkersAreRefusedAsOneBased()
        {
            var c = Case.Check(Case.OneBased());
            Print("1-based", c);
            Assert.That(c.Rms, Is.GreaterThan(MarkerCheck.RefuseRms));
            Assert.That(c.LooksOneBased, Is.True);
            Assert.That(c.ShiftedSide, Is.EqualTo("both"), "source and target both shifted back fit best");
            Assert.That(c.ShiftedRms, Is.EqualTo(Case.Check(new MarkerSet(Case.Good.Pairs.Where(q => q.Source + 1 < Case.Source.VertexCount))).Rms).Within(1e-12));
            var e = Assert.Throws<MarkerException>(() => c.Enforce(accept: false));
            TestContext.WriteLine(e.Message);
            Assert.That(e.Message, Does.Contain("The indices look 1-based (OBJ's numbering): every index less one fits").And.Contain("marker files use 0-based indices (subtract 1)"));
            Assert.That(e.Message, Does.Not.Contain("swapped"));
        }

        [Test]
        public void OneBasedMarkersThatReachPastTheLastVertexGetTheHintWithTheRangeError()
        {
            var m = Case.OneBased(keepLast: true);
            var e = Assert.Throws<MarkerException>(() => MeshCorrespondence.Validate(Case.Source.Positions, Case.Source.Triangles,
                                                                                       Case.Target.Positions, Case.Target.Triangles, m, "m.json"));
            Assert.That(e.Message, Does.Contain($"source vertex {Case.Source.VertexCount} is out of range"));
            Assert.That(e.Message, Does.Contain("the source indices look 1-based").And.Contain("subtract 1"));
            // A marker on vertex 0 rules 1-based out: no hint.
            var zero = new MarkerSet(m.Pairs.Concat(new[] { new MarkerPair(0, 0) }));
            e = Assert.Throws<MarkerException>(() => MeshCorrespondence.Validate(Case.Source.Positions, Case.Source.Triangles,
                                                                                   Case.Target.Positions, Case.Target.Triangles, zero, "m.json"));
            Assert.That(e.Message, Does.Not.Contain("1-based"));
        }

        [Test]
        public void AcceptedMarkersAreUsedWithAWarning()
        {
            var c = Case.Check(Case.Swapped()).Enforce(accept: true);
            Assert.That(c.Accepted, Is.True);
            Assert.That(c.Warnings, Has.Count.EqualTo(1));
            Assert.That(c.Warnings[0], Does.StartWith("m.json: markers accepted (--accept-markers)").And.Contain("swapped left/right").And.Contain("Worst pairs: pair "));
        }

        [Test]
        public void ALooseFitIsWarnedAboutButNotRefused()
        {
            // The target 1.4× wider than the similarity can absorb: legitimate markers, a loose fit.
            var loose = SyntheticMarkerCase.Build(stretchX: 1.4);
            var c = MarkerCheck.Run(loose.Source.Positions, loose.Target.Positions, loose.Good, "m.json");
            Print("loose", c);
            Assert.That(c.Rms, Is.InRange(MarkerCheck.WarnRms, MarkerCheck.RefuseRms));
            Assert.That(c.Diagnoses, Is.Empty, "neither mistake: mirroring or shifting does not help");
            var warnings = c.Enforce(accept: false).Warnings;
            Assert.That(warnings, Has.Count.EqualTo(1));
            Assert.That(warnings[0], Does.StartWith("m.json: the markers fit the target loosely: after the markers' similarity alignment their residual is "));
            Assert.That(warnings[0], Does.Contain("warned above 4%, refused above 10%").And.Contain("Worst pairs: pair "));
        }

        [Test]
        public void ResidualsAreRelativeToTheTargetsDiagonal()
        {
            var m = Case.Swapped();
            var c = Case.Check(m);
            var scaled = MarkerCheck.Run(Case.Source.Positions, Case.Target.Positions.Select(p => 250 * p).ToArray(), m, "m.json");
            Assert.That(scaled.Rms, Is.EqualTo(c.Rms).Within(1e-9));
            Assert.That(scaled.TargetDiagonal, Is.EqualTo(250 * c.TargetDiagonal).Within(1e-9 * scaled.TargetDiagonal));
            var sourceScaled = MarkerCheck.Run(Case.Source.Positions.Select(p => 0.001 * p).ToArray(), Case.Target.Positions, m, "m.json");
            Assert.That(sourceScaled.Rms, Is.EqualTo(c.Rms).Within(1e-9), "the source's unit does not matter");
        }

        [Test]
        public void AFitAllowedToMirrorUndoesAReflection()
        {
            var random = new Random(3);
            var p = Enumerable.Range(0, 20).Select(_ => new Vec3(random.NextDouble(), random.NextDouble(), random.NextDouble())).ToList();
            var mirrored = p.Select(v => 2 * new Vec3(-v.X, v.Y, v.Z) + new Vec3(1, 2, 3)).ToList();
            var proper = SimilarityTransform.Fit(p, mirrored);
            var any = SimilarityTransform.Fit(p, mirrored, allowReflection: true);
            Assert.That(proper.Rotation.Determinant, Is.EqualTo(1).Within(1e-9), "the transfer's fit never mirrors");
            Assert.That(proper.RmsError, Is.GreaterThan(0.1));
            Assert.That(any.RmsError, Is.LessThan(1e-9));
            Assert.That(any.Rotation.Determinant, Is.EqualTo(-1).Within(1e-9));
            Assert.That(any.Scale, Is.EqualTo(2).Within(1e-9));
        }

        [Test]
        public void TheCorrespondenceStepChecksBeforeDeforming()
        {
            var log = new StringWriter();
            var e = Assert.Throws<MarkerException>(() => CorrespondenceStep.CheckMarkers(Case.Source.Positions, Case.Source.Triangles,
                Case.Target.Positions, Case.Target.Triangles, Case.Swapped(), "swapped.json", acceptMarkers: false, log));
            Assert.That(e.File, Is.EqualTo("swapped.json"));
            Assert.That(log.ToString(), Does.StartWith("markers: residual after their similarity alignment "));
            var good = CorrespondenceStep.CheckMarkers(Case.Source.Positions, Case.Source.Triangles,
                Case.Target.Positions, Case.Target.Triangles, Case.Good, "good.json", acceptMarkers: false, null);
            Assert.That(good.Warnings, Is.Empty);
        }
    }
}
