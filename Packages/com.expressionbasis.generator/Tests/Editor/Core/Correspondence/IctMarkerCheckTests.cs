using System;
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
    /// <summary>The 68 landmarks between the ICT generic face and another person (a seeded mix of
    /// the identity modes) re-tessellated, renumbered and moved into metres, Z-up: right, swapped
    /// left/right, and written 1-based. Skipped where ../shared/data is absent.</summary>
    [Category("ICT")]
    public class IctMarkerCheckTests
    {
        /// <summary>Each landmark's left/right counterpart in the 68-point multi-PIE order (jaw 0–16,
        /// brows 17–26, nose 27–35, eyes 36–47, mouth 48–67; midline points are their own).</summary>
        static readonly int[] Mirror68 =
        {
            16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0,
            26, 25, 24, 23, 22, 21, 20, 19, 18, 17,
            27, 28, 29, 30, 35, 34, 33, 32, 31,
            45, 44, 43, 42, 47, 46, 39, 38, 37, 36, 41, 40,
            54, 53, 52, 51, 50, 49, 48, 59, 58, 57, 56, 55,
            64, 63, 62, 61, 60, 67, 66, 65,
        };

        static ObjMesh _face, _target;
        static MarkerSet _landmarks;

        static void Load()
        {
            var ict = SharedData.IctOrIgnore();
            if (_face != null) return;
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            _face = IctFace.Extract(full, "face");
            var person = IctFace.Extract(IctTarget.Build(ict), "person");
            var retessellated = IctFace.Retessellate(person, 7, out var permutation);
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            _target = retessellated.WithPositions(retessellated.Positions.Select(p => 0.01 * (rx * p) + new Vec3(0.3, -0.2, 1.1)).ToArray());
            _landmarks = IctFace.Landmarks(ict, permutation);
            // The table is the face's own symmetry: each landmark's counterpart is near its mirror image (x ↦ −x, centimetres).
            for (int i = 0; i < 68; i++)
            {
                var a = _face.Positions[_landmarks.Pairs[i].Source];
                var b = _face.Positions[_landmarks.Pairs[Mirror68[i]].Source];
                Assert.That((new Vec3(-a.X, a.Y, a.Z) - b).Length, Is.LessThan(0.5), $"landmark {i} ↔ {Mirror68[i]}");
            }
        }

        static MarkerCheck Check(MarkerSet m, string name, bool accept = false) =>
            CorrespondenceStep.CheckMarkers(_face.Positions, _face.Triangles, _target.Positions, _target.Triangles, m, name, accept, null);

        static void Print(string what, MarkerCheck c) =>
            TestContext.WriteLine($"{what,-10} RMS {100 * c.Rms:F3}%  mirrored {100 * c.MirroredRms:F3}%  shifted ({c.ShiftedSide}) {100 * c.ShiftedRms:F3}%  worst {100 * c.Residuals[c.Worst[0]]:F2}% of the diagonal");

        [Test]
        public void TheLandmarksOnAnotherPersonFitWithoutAWarning()
        {
            Load();
            var c = Check(_landmarks, "landmarks.json");
            Print("landmarks", c);
            // Measured 0.48% RMS (worst pair 0.98%): two people's faces, one similarity apart.
            Assert.That(c.Rms, Is.LessThan(MarkerCheck.DiagnoseAboveRms));
            Assert.That(c.Warnings, Is.Empty);
        }

        [Test]
        public void LandmarksSwappedLeftRightAreRefusedAsSwapped()
        {
            Load();
            var swapped = new MarkerSet(_landmarks.Pairs.Select((p, i) => new MarkerPair(p.Source, _landmarks.Pairs[Mirror68[i]].Target, p.Name)));
            var c = MarkerCheck.Run(_face.Positions, _target.Positions, swapped, "swapped.json");
            Print("swapped", c);
            var e = Assert.Throws<MarkerException>(() => Check(swapped, "swapped.json"));
            TestContext.WriteLine(e.Message);
            Assert.That(e.Message, Does.StartWith("swapped.json: the markers do not fit the target"));
            Assert.That(e.Message, Does.Contain("The markers look swapped left/right: a mirrored fit matches"));
            Assert.That(e.Message, Does.Not.Contain("1-based"));
            Assert.That(e.Message, Does.Contain("Worst pairs: pair ").And.Contain("(\"landmark "));
            Assert.That(c.Rms / Check(_landmarks, "l").Rms, Is.GreaterThan(10), "many times the right landmarks' residual");
        }

        [Test]
        public void LandmarksWritten1BasedAreRefusedAs1Based()
        {
            Load();
            var oneBased = new MarkerSet(_landmarks.Pairs.Select(p => new MarkerPair(p.Source + 1, p.Target + 1, p.Name)));
            var c = MarkerCheck.Run(_face.Positions, _target.Positions, oneBased, "one-based.json");
            Print("1-based", c);
            var e = Assert.Throws<MarkerException>(() => Check(oneBased, "one-based.json"));
            TestContext.WriteLine(e.Message);
            Assert.That(e.Message, Does.StartWith("one-based.json: the markers do not fit the target"));
            Assert.That(e.Message, Does.Contain("The indices look 1-based (OBJ's numbering)").And.Contain("subtract 1"));
            Assert.That(e.Message, Does.Not.Contain("swapped"));
            Assert.That(c.ShiftedSide, Is.EqualTo("both"));

            // Only the source's indices 1-based: its neighbours in the file's order are mostly near,
            // so the RMS stays below the warning (measured 2.5%) while a few markers land far
            // (14%); the shift is recognised all the same, as a warning.
            var sourceOnly = new MarkerSet(_landmarks.Pairs.Select(p => new MarkerPair(p.Source + 1, p.Target, p.Name)));
            var s = Check(sourceOnly, "source-one-based.json");
            Print("source+1", s);
            Assert.That(s.Warnings, Has.Count.EqualTo(1));
            Assert.That(s.Warnings[0], Does.Contain("The source indices look 1-based"));
        }
    }
}
