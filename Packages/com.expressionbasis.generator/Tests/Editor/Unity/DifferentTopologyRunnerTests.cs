using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The window's transfer between meshes of different topology: markers from the
    /// CorrespondenceMarkers asset → the core's correspondence → transfer through M → blendshapes.</summary>
    public class DifferentTopologyRunnerTests : SampleFolderTests
    {
        // The sample head at another resolution (40 × 56 quads instead of 48 × 64, eyes 8 × 12 instead of 10 × 16).
        internal static readonly SampleHead.Proportions Other = SampleHead.SourceProportions.WithResolution(40, 56, 8, 12);

        [SetUp]
        public void WriteOtherTessellation()
        {
            var target = SampleHead.Neutral(Other, "other_neutral");
            AtomicFile.WriteAllText(Path.Combine(_dir, "other_neutral.obj"), MeshToString.Write(target, target.Positions));
        }

        /// <summary>Markers where both grids have a vertex: source ring 6k ↔ target ring 5k,
        /// segment 8j ↔ 7j (vertex 1 + (ring − 1)·segments + segment), and each eye's two poles.</summary>
        internal static CorrespondenceMarkers GridMarkers()
        {
            var m = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            for (int k = 1; k <= 7; k++)
                for (int j = 0; j < 8; j++)
                    m.Add(new MarkerPair(1 + (6 * k - 1) * 64 + 8 * j, 1 + (5 * k - 1) * 56 + 7 * j));
            int sHead = 2 + 47 * 64, tHead = 2 + 39 * 56, sEye = 2 + 9 * 16, tEye = 2 + 7 * 12;
            for (int eye = 0; eye < 2; eye++)
            {
                m.Add(new MarkerPair(sHead + eye * sEye, tHead + eye * tEye, eye == 0 ? "right pupil" : "left pupil"));
                m.Add(new MarkerPair(sHead + eye * sEye + sEye - 1, tHead + eye * tEye + tEye - 1));
            }
            return m;
        }

        [Test]
        public void OtherTessellationWithMarkersGivesBlendShapesWithFiniteDeltas()
        {
            var markers = GridMarkers();
            var q = Request("other_neutral", markers.ToMarkerSet());
            q.ObjOutputFiles.Add(Path.Combine(_dir, "out", q.ShapeNames[0] + ".obj"));
            var phases = new List<string>();
            var runner = new TransferRunner();
            runner.Progress = (phase, f) => { lock (phases) phases.Add(phase); };
            var outcome = runner.Run(q, CancellationToken.None);

            Assert.That(outcome.Correspondence, Is.Not.Null, "different vertex counts go through the correspondence");
            Assert.That(outcome.Correspondence.Rounds, Has.Count.EqualTo(6));
            Assert.That(phases.Count(p => p.StartsWith("correspondence: round", StringComparison.Ordinal)), Is.EqualTo(6), "each round is reported");
            var target = ObjMesh.Read(q.TargetObjFile);
            Assert.That(outcome.Result.Shapes.All(s => s.Length == target.VertexCount));

            var mesh = OutputWriter.BuildMesh(outcome, q.ShapeNames, "other");
            Assert.That(mesh.blendShapeCount, Is.EqualTo(q.ShapeNames.Count));
            var dv = new Vector3[mesh.vertexCount];
            var dn = new Vector3[mesh.vertexCount];
            for (int s = 0; s < mesh.blendShapeCount; s++)
            {
                mesh.GetBlendShapeFrameVertices(s, 0, dv, dn, null);
                Assert.That(dv.All(d => float.IsFinite(d.x) && float.IsFinite(d.y) && float.IsFinite(d.z)), q.ShapeNames[s] + ": finite deltas");
                Assert.That(dn.All(d => float.IsFinite(d.x) && float.IsFinite(d.y) && float.IsFinite(d.z)), q.ShapeNames[s] + ": finite delta normals");
                Assert.That(dv.Max(d => d.magnitude), Is.GreaterThan(0f), q.ShapeNames[s] + " moves the target");
            }

            // The head is parametric, so the truth is known at every target vertex; the core's
            // own test bounds the accuracy, this only checks the window's path is the same one
            // (a wrong map or alignment gives errors of the order of the displacement itself).
            // Measured: 0.23–0.65% mean of each expression's largest displacement; bound 2%.
            for (int e = 0; e < q.ShapeNames.Count; e++)
            {
                var truth = SampleHead.Expression(Other, q.ShapeNames[e], "t").Positions;
                double largest = truth.Zip(target.Positions, (a, b) => (a - b).Length).Max();
                double mean = outcome.Result.Shapes[e].Zip(truth, (a, b) => (a - b).Length).Average() / largest;
                TestContext.WriteLine($"{q.ShapeNames[e],-10} mean deviation {100 * mean:F3}% of the largest displacement");
                Assert.That(mean, Is.LessThan(0.02), q.ShapeNames[e]);
            }
            Assert.That(ObjMesh.Read(q.ObjOutputFiles[0]).VertexCount, Is.EqualTo(target.VertexCount));
        }

        [Test]
        public void UnityMeshInAnotherVertexOrderWorksWithMarkersInItsWeldedOrder()
        {
            // The sample's target as a Unity mesh (split at seams, then welded): the same surface
            // as target_neutral.obj, but its vertices are in corner order. Markers give welded indices.
            var obj = ObjMesh.Read(Path.Combine(_dir, "target_neutral.obj"));
            var welded = MeshWelder.Weld(UnityMeshBuilder.FromObj(obj, out var objLayout));
            var objToWelded = new int[obj.VertexCount];
            for (int v = 0; v < objLayout.VertexCount; v++) objToWelded[objLayout.VertexToPosition[v]] = welded.Layout.VertexToPosition[v];
            Assume.That(objToWelded.Select((w, i) => w != i).Any(b => b), "the welded order differs from the file's");
            var markers = new MarkerSet();
            for (int i = 0; i < 48 * 64; i += 75) markers.Pairs.Add(new MarkerPair(i, objToWelded[i]));
            int sHead = 2 + 47 * 64, sEye = 2 + 9 * 16;
            foreach (int i in new[] { sHead, sHead + sEye }) markers.Pairs.Add(new MarkerPair(i, objToWelded[i]));

            var direct = new TransferRunner().Run(Request("target_neutral", null), CancellationToken.None);
            var q = Request("target_neutral", markers);
            q.TargetObjFile = null;
            q.TargetMesh = welded;
            var outcome = new TransferRunner().Run(q, CancellationToken.None);
            Assert.That(outcome.Correspondence, Is.Not.Null, "same count, other triangles: the correspondence is used");
            // Against the same-topology transfer onto the OBJ, vertex by vertex through the
            // welding: measured 0.007–0.23% mean of the largest displacement; bound 2%.
            for (int e = 0; e < q.ShapeNames.Count; e++)
            {
                var same = direct.Result.Shapes[e];
                double largest = same.Zip(obj.Positions, (a, b) => (a - b).Length).Max();
                double mean = Enumerable.Range(0, obj.VertexCount).Average(i => (outcome.Result.Shapes[e][objToWelded[i]] - same[i]).Length) / largest;
                TestContext.WriteLine($"{q.ShapeNames[e],-10} mean difference from the same-topology transfer {100 * mean:F3}%");
                Assert.That(mean, Is.LessThan(0.02), q.ShapeNames[e]);
            }
        }

        [Test]
        public void MarkerOutOfRangeIsShownNamingTheMarkersAndThePair()
        {
            var markers = GridMarkers();
            markers.Add(new MarkerPair(5, 999999, "nose tip"));
            var q = Request("other_neutral", markers.ToMarkerSet());
            var e = Assert.Throws<MarkerException>(() => new TransferRunner().Run(q, CancellationToken.None));
            string shown = ErrorText.Describe(new AggregateException(e));
            Assert.That(shown, Does.Contain("Assets/Markers.asset").And.Contain($"pair {markers.Pairs.Count} (\"nose tip\")").And.Contain("target vertex 999999 is out of range"));
        }

        [Test]
        public void DuplicateAndTooFewMarkersAreShown()
        {
            var duplicate = new MarkerSet(new[] { new MarkerPair(1, 1), new MarkerPair(65, 57), new MarkerPair(1, 200) });
            var e = Assert.Throws<MarkerException>(() => new TransferRunner().Run(Request("other_neutral", duplicate), CancellationToken.None));
            Assert.That(ErrorText.Describe(e), Does.Contain("pair 3: source vertex 1 is already used by pair 1"));

            var few = new MarkerSet(new[] { new MarkerPair(1, 1), new MarkerPair(65, 57) });
            e = Assert.Throws<MarkerException>(() => new TransferRunner().Run(Request("other_neutral", few), CancellationToken.None));
            Assert.That(ErrorText.Describe(e), Does.StartWith("Correspondence markers: Assets/Markers.asset").And.Contain("at least 3"));

            // Markers only on the head: the eyes (separate pieces) have none, which the window's
            // "Require a marker on every source piece" (--require-all-pieces) refuses.
            var headOnly = new MarkerSet(GridMarkers().Pairs.Take(56));
            var strict = Request("other_neutral", headOnly);
            strict.RequireAllPieces = true;
            e = Assert.Throws<MarkerException>(() => new TransferRunner().Run(strict, CancellationToken.None));
            Assert.That(ErrorText.Describe(e), Does.Contain("piece"));
        }

        [Test]
        public void PiecesWithoutMarkersAreLeftOutAndTheWindowsSettingsReachTheJob()
        {
            var q = Request("other_neutral", new MarkerSet(GridMarkers().Pairs.Take(56)));
            q.Transfer.UnmatchedPieces = ExpressionBasis.Solve.UnmatchedPieceMotion.Follow;
            var outcome = new TransferRunner().Run(q, CancellationToken.None);
            Assert.That(outcome.Job.Pieces.Source.Select(p => p.InMap), Is.EqualTo(new[] { true, false, false }), "the eyes are left out");
            Assert.That(outcome.Job.Pieces.TargetLine(q.Transfer.UnmatchedPieces), Does.Contain("following the nearest transferred surface rigidly 2"));
            Assert.That(outcome.Result.FollowingPieceCount, Is.EqualTo(2));
            Assert.That(TransferRunner.JobRequest(q).Correspondence.RequireAllPieces, Is.False);
            q.RequireAllPieces = true;
            Assert.That(TransferRunner.JobRequest(q).Correspondence.RequireAllPieces, Is.True);
        }

        [Test]
        public void CancelDuringTheCorrespondenceWritesNothing()
        {
            var q = Request("other_neutral", GridMarkers().ToMarkerSet());
            var output = Path.Combine(_dir, "out", "x.obj");
            q.ObjOutputFiles.Add(output);
            var cancel = new CancellationTokenSource();
            var runner = new TransferRunner();
            runner.Progress = (phase, f) => { if (phase.StartsWith("correspondence: round 1/", StringComparison.Ordinal)) cancel.Cancel(); };
            Assert.That(() => runner.Run(q, cancel.Token), Throws.InstanceOf<OperationCanceledException>());
            Assert.That(File.Exists(output), Is.False);
        }

        [Test]
        public void WindowListsMarkerProblemsBeforeGenerateWhenCountsDiffer()
        {
            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            markers.Add(new MarkerPair(0, 0));
            markers.Add(new MarkerPair(1, 50, "chin"));
            var s = new GenerateSettings
            {
                SourceNeutralPath = "Assets/s.obj",
                Shapes = { new ShapeEntry { Name = "smile", AssetPath = "Assets/smile.obj" } },
                TargetObjPath = "Assets/t.obj",
                HasMarkers = true,
                SourceVertexCount = 100,
                TargetVertexCount = 40,
                MarkerProblems = markers.Validate(100, 40),
            };
            var problems = GenerateSettingsValidation.Problems(s);
            Assert.That(problems, Has.Count.EqualTo(1));
            Assert.That(problems[0], Does.StartWith("Correspondence markers: pair 2 (\"chin\"): target vertex 50 is out of range"));
            s.TargetVertexCount = 100; // same counts: the markers are not used, so they do not block
            Assert.That(GenerateSettingsValidation.Problems(s), Is.Empty);
        }
    }
}
