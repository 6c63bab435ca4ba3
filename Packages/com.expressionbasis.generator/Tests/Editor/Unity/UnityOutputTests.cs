using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The outputs for Unity targets: materials per submesh, a SkinnedMeshRenderer target
    /// kept rigged, marker edits recorded only on change, the preview's framing, batch mode's
    /// Unity outputs.</summary>
    public class UnityOutputTests : SampleFolderTests
    {


        [Test]
        public void CharacterHasOneMaterialPerSubmesh()
        {
            var obj = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl skin\nf 1 2 3\nusemtl eyes\nf 2 4 3\nusemtl teeth\nf 1 3 4\n", "three.obj");
            var mesh = UnityMeshBuilder.FromObj(obj, out _);
            var go = OutputWriter.CreateCharacter(mesh, "three");
            var smr = go.GetComponent<SkinnedMeshRenderer>();
            Assert.That(smr.sharedMaterials, Has.Length.EqualTo(3));
            var mine = new[] { new Material(Shader.Find("Hidden/Internal-Colored")), new Material(Shader.Find("Hidden/Internal-Colored")), new Material(Shader.Find("Hidden/Internal-Colored")) };
            Assert.That(OutputWriter.CreateCharacter(mesh, "three", mine).GetComponent<SkinnedMeshRenderer>().sharedMaterials, Is.EqualTo(mine),
                "a Unity target's own materials are reused");
        }

        /// <summary>The sample's target as a rigged Unity mesh in the file's vertex order (so the
        /// same topology as the source), with a blendshape of its own and one named like an expression.</summary>
        static SkinnedMeshRenderer RiggedTarget(string objPath, string clash)
        {
            var obj = ObjMesh.Read(objPath, keepLayout: false);
            var mesh = new Mesh { name = "target_neutral", indexFormat = UnityEngine.Rendering.IndexFormat.UInt32 };
            mesh.SetVertices(obj.Positions.Select(Handedness.ToUnity).ToArray());
            var t = (int[])obj.Triangles.Clone();
            Handedness.ReverseWinding(t);
            mesh.SetTriangles(t, 0);
            mesh.bindposes = new[] { Matrix4x4.identity, Matrix4x4.identity, Matrix4x4.identity };
            mesh.AddBlendShapeFrame("artist_brow", 100f, new Vector3[mesh.vertexCount], null, null);
            mesh.AddBlendShapeFrame(clash, 100f, new Vector3[mesh.vertexCount], null, null);
            var go = new GameObject("Rigged head");
            var smr = go.AddComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            return smr;
        }

        [Test]
        public void SkinnedTargetGetsACopyOfItsMeshWithTheNewShapesOnItsOwnRenderer()
        {
            var shapes = ShapeFiles();
            var names = shapes.Select(Path.GetFileNameWithoutExtension).ToList();
            var smr = RiggedTarget(Path.Combine(_dir, "target_neutral.obj"), names[0]);
            var original = smr.sharedMesh;
            var settings = new GenerateSettings
            {
                SourceNeutralPath = "Assets/s.obj", TargetName = "Rigged head", TargetIsMesh = true, TargetIsSkinned = true,
                AssignToTarget = true, OutputFolder = "Assets/Rigged" + Guid.NewGuid().ToString("N"),
                TargetShapeNames = new List<string> { "artist_brow", names[0] },
            };
            var plan = OutputPlan.For(settings, names);
            Assert.That(plan.PrefabPath, Is.Null, "the target itself is the character: no prefab of an unrigged copy");
            Assert.That(plan.ReplacedShapes, Is.EqualTo(new[] { names[0] }));
            Assert.That(plan.ReplaceMessage(_ => false), Does.Contain(names[0]).And.Not.Contain("artist_brow"));

            var q = new TransferRequest
            {
                SourceNeutralFile = Path.Combine(_dir, "source_neutral.obj"), ShapeFiles = shapes, ShapeNames = names,
                TargetMesh = MeshWelder.Weld(original), TargetName = "Rigged head",
            };
            var outcome = new TransferRunner().Run(q, CancellationToken.None);
            Assert.That(outcome.Correspondence, Is.Null, "vertices in the file's order: same topology");
            var mesh = OutputWriter.BuildMesh(outcome, names, "Rigged head Expression Basis", original);
            var shown = OutputWriter.Save(mesh, settings, plan, smr, smr.sharedMaterials);

            Assert.That(shown, Is.SameAs(smr.gameObject), "no new, unrigged object");
            Assert.That(smr.sharedMesh, Is.SameAs(mesh));
            Assert.That(mesh, Is.Not.SameAs(original));
            Assert.That(mesh.bindposes, Has.Length.EqualTo(3));
            var shapeNames = Enumerable.Range(0, mesh.blendShapeCount).Select(mesh.GetBlendShapeName).ToList();
            Assert.That(shapeNames[0], Is.EqualTo("artist_brow"));
            Assert.That(shapeNames, Is.EquivalentTo(new[] { "artist_brow" }.Concat(names)));
            Assert.That(original.blendShapeCount, Is.EqualTo(2), "the artist's mesh is not changed");
            var dv = new Vector3[mesh.vertexCount];
            mesh.GetBlendShapeFrameVertices(mesh.GetBlendShapeIndex(names[0]), 0, dv, null, null);
            Assert.That(dv.Max(d => d.magnitude), Is.GreaterThan(0f), "the clashing shape now holds the transferred expression");
            var player = smr.GetComponent<ExpressionBasisPlayer>();
            Assert.That(player, Is.Not.Null);
            Assert.That(player.SetWeight(names[1], 50f), Is.True);
            Assert.That(AssetDatabase.LoadAssetAtPath<Mesh>(plan.MeshAssetPath), Is.SameAs(mesh));
        }

        [Test]
        public void AssigningToTheTargetNeedsASkinnedRenderer()
        {
            var s = new GenerateSettings { SourceNeutralPath = "Assets/s.obj", TargetObjPath = "Assets/t.obj", AssignToTarget = true };
            s.Shapes.Add(new ShapeEntry { Name = "smile", AssetPath = "Assets/smile.obj" });
            Assert.That(GenerateSettingsValidation.Problems(s), Has.Some.Contains("SkinnedMeshRenderer"));
            var go = new GameObject("head");
            var smr = go.AddComponent<SkinnedMeshRenderer>();
            Assert.That(TargetResolver.SkinnedRendererOf(go), Is.SameAs(smr));
            Assert.That(TargetResolver.SkinnedRendererOf(smr), Is.SameAs(smr));
            Assert.That(TargetResolver.SkinnedRendererOf(new Mesh()), Is.Null);
        }

        [Test]
        public void MarkerMeshesAreRecordedForUndoOnlyWhenTheyChange()
        {
            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            var a = new Mesh();
            var b = new Mesh();
            // Mesh assets: an asset can only refer to assets (see UnityBehaviourTests).
            string folder = "Assets/Edits" + System.Guid.NewGuid().ToString("N");
            UnityEditor.AssetDatabase.CreateFolder("Assets", folder.Substring("Assets/".Length));
            UnityEditor.AssetDatabase.CreateAsset(a, folder + "/a.asset");
            UnityEditor.AssetDatabase.CreateAsset(b, folder + "/b.asset");
            int recorded = 0;
            Assert.That(MarkerEdits.SetMeshes(markers, null, null, _ => recorded++), Is.False);
            Assert.That(recorded, Is.EqualTo(0), "a repaint with nothing changed records nothing");
            Assert.That(MarkerEdits.SetMeshes(markers, a, b, m => { recorded++; Assert.That(m.SourceMesh, Is.Null, "recorded before the change"); }), Is.True);
            Assert.That(recorded, Is.EqualTo(1));
            Assert.That(markers.SourceMesh, Is.SameAs(a));
            Assert.That(markers.TargetMesh, Is.SameAs(b));
            Assert.That(MarkerEdits.SetMeshes(markers, a, b, _ => recorded++), Is.False);
            Assert.That(MarkerEdits.SetMeshes(markers, a, a, _ => recorded++), Is.True);
            Assert.That(recorded, Is.EqualTo(2));

            // A scene object showing b: stored as b, and the next repaint with it changes nothing.
            var shown = new GameObject("b in the scene");
            shown.AddComponent<MeshFilter>().sharedMesh = b;
            Assert.That(MarkerEdits.SetMeshes(markers, a, shown, _ => recorded++), Is.True);
            Assert.That(markers.TargetMesh, Is.SameAs(b));
            Assert.That(MarkerEdits.SetMeshes(markers, a, shown, _ => recorded++), Is.False, "no Undo step per repaint");
            var procedural = new GameObject("procedural");
            procedural.AddComponent<MeshFilter>().sharedMesh = new Mesh();
            Assert.Throws<System.ArgumentException>(() => MarkerEdits.SetMeshes(markers, a, procedural, _ => recorded++));
            Assert.That(recorded, Is.EqualTo(3), "a refused object records nothing");
        }

        [Test]
        public void PreviewFramingComesFromTheNeutral()
        {
            var neutral = new[] { new Vector3(2, 0, 0), new Vector3(4, 0, 0), new Vector3(3, 2, 0) };
            var frame = PreviewFraming.Fit(neutral, 1.1f);
            MeshBounds.Sphere(neutral.Select(frame.Apply).ToArray(), out var c, out float r);
            Assert.That(r, Is.EqualTo(1f).Within(1e-5f));
            Assert.That((c - new Vector3(1.1f, 0, 0)).magnitude, Is.LessThan(1e-5f));
            Assert.That(ExpressionPreview.FieldOfView, Is.EqualTo(30f));
        }

        [Test]
        public void BatchModeWritesTheMeshAssetThroughTheWindowsPipeline()
        {
            string folder = "Assets/Batch" + Guid.NewGuid().ToString("N");
            var objOut = Path.Combine(_dir, "objs");
            var args = new List<string>
            {
                "generate", "--source-neutral", Path.Combine(_dir, "source_neutral.obj"), "--source-shapes", Path.Combine(_dir, "source_expressions"),
                "--target-neutral", Path.Combine(_dir, "target_neutral.obj"), "--unity-output", folder, "--out", objOut, "--quiet",
            };
            Assert.That(BatchUnityOutput.Requested(args), Is.True);
            var output = new StringWriter();
            var err = new StringWriter();
            Assert.That(BatchUnityOutput.Run(args, output, err), Is.EqualTo(ExitCode.Success), err.ToString());
            var mesh = AssetDatabase.LoadAssetAtPath<Mesh>(folder + "/target_neutral_ExpressionBasis.asset");
            Assert.That(mesh, Is.Not.Null, output.ToString());
            Assert.That(Enumerable.Range(0, mesh.blendShapeCount).Select(mesh.GetBlendShapeName), Is.EqualTo(ShapeFiles().Select(Path.GetFileNameWithoutExtension)));
            Assert.That(Directory.GetFiles(objOut, "*.obj"), Has.Length.EqualTo(mesh.blendShapeCount));

            err = new StringWriter();
            Assert.That(BatchUnityOutput.Run(args, new StringWriter(), err), Is.EqualTo(ExitCode.Usage), "an existing asset is not replaced without --overwrite");
            Assert.That(err.ToString(), Does.Contain("--overwrite"));
            Assert.That(AssetDatabase.LoadAssetAtPath<Mesh>(folder + "/target_neutral_ExpressionBasis.asset"), Is.SameAs(mesh));

            // Every command-line option works in batch mode: the same job, with the Unity asset as one more sink.
            var gltfPath = Path.Combine(_dir, "batch.gltf");
            var reportPath = Path.Combine(_dir, "batch-report.json");
            var all = args.Concat(new[] { "--gltf", gltfPath, "--report", reportPath, "--no-align", "--pin-tolerance", "1e-5", "--threads", "1", "--overwrite" }).ToList();
            Assert.That(BatchUnityOutput.Run(all, new StringWriter(), err = new StringWriter()), Is.EqualTo(ExitCode.Success), err.ToString());
            Assert.That(File.Exists(gltfPath) && File.Exists(reportPath), Is.True, "glTF and report written beside the asset");
            Assert.That(File.ReadAllText(reportPath), Does.Contain("\"pin\": \"on\""));
            var outside = args.Select(a => a == folder ? "Library/x" : a).ToList();
            Assert.That(BatchUnityOutput.Run(outside, new StringWriter(), new StringWriter()), Is.EqualTo(ExitCode.Usage));
        }
    }
}
