using System;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>Generate against Unity's behaviour as the stand-in now models it: folders the
    /// AssetDatabase knows, markers for the mesh they were placed on, one Undo group, the render
    /// pipeline's material, the preview's key light, Play Mode.</summary>
    public class UnityBehaviourTests : SampleFolderTests
    {
        [Test]
        public void OutputFolderIsMadeThroughTheAssetDatabaseBeforeTheWorkerWritesObjs()
        {
            string name = "Objs" + Guid.NewGuid().ToString("N");
            var s = new GenerateSettings { OutputFolder = "Assets/" + name, TargetName = "target", WriteObjs = true, CreatePrefab = false, AddToScene = false };
            var q = Request();
            var plan = OutputPlan.For(s, q.ShapeNames);
            q.ObjOutputFiles = plan.ObjPaths.Select(Path.GetFullPath).ToList();
            q.OutputFolder = s.OutputFolder;
            try
            {
                var run = WindowRun.Start(q);
                run.Runner.Task.Wait();
                var outcome = run.Finish();
                OutputWriter.Save(OutputWriter.BuildMesh(outcome, q.ShapeNames, "target"), s, plan, out var asset);
                Assert.That(AssetDatabase.IsValidFolder(s.OutputFolder), Is.True);
                Assert.That(AssetDatabase.IsValidFolder(s.OutputFolder + " 1"), Is.False, "no second folder beside the OBJs' one");
                Assert.That(AssetDatabase.GetAssetPath(asset), Is.EqualTo(plan.MeshAssetPath));
                Assert.That(File.Exists(plan.ObjPaths[0]), Is.True, "the OBJs are in the same folder");
            }
            finally
            {
                foreach (var d in new[] { s.OutputFolder, s.OutputFolder + " 1" })
                    if (Directory.Exists(d)) Directory.Delete(d, true);
            }
        }

        [Test]
        public void MarkersPlacedOnTheObjAreRefusedForAReorderedSceneInstance()
        {
            // The sample's target as Unity imports it (split at seams, then welded): the same
            // vertex count as target_neutral.obj, in another order.
            string targetFile = Path.Combine(_dir, "target_neutral.obj");
            var obj = ObjMesh.Read(targetFile);
            var instance = UnityMeshBuilder.FromObj(obj, out _);
            var welded = MeshWelder.Weld(instance);
            Assume.That(welded.Positions.Length, Is.EqualTo(obj.VertexCount));

            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            // Pairs placed on the OBJ asset's vertices: a good correspondence for the file's order.
            for (int i = 0; i < 48 * 64; i += 75) markers.Add(new MarkerPair(i, i));
            int sHead = 2 + 47 * 64, sEye = 2 + 9 * 16;
            foreach (int i in new[] { sHead, sHead + sEye }) markers.Add(new MarkerPair(i, i));
            var source = MarkerMeshes.OfObjFile(Path.Combine(_dir, "source_neutral.obj"));
            markers.RecordMeshes("Assets/source_neutral.obj", source, "Assets/target_neutral.obj", MarkerMeshes.OfObjFile(targetFile));

            var q = Request("target_neutral", markers.ToMarkerSet());
            q.TargetObjFile = null;
            q.TargetMesh = welded;
            q.MarkersMadeFor = markers.MadeFor;
            var e = Assert.Throws<InputException>(() => new TransferRunner().Run(q, CancellationToken.None));
            Assert.That(ErrorText.Describe(e), Does.Contain("Assets/Markers.asset").And.Contain("placed on the target Assets/target_neutral.obj")
                .And.Contain("Place them again"));

            // Markers placed on the instance itself are its own.
            markers.RecordMeshes("Assets/source_neutral.obj", source, "", MarkerMeshes.OfMesh(instance));
            Assert.That(markers.MadeFor.Mismatch("Assets/source_neutral.obj", source, "", MarkerMeshes.OfWelded(welded)), Is.Null);
        }

        [Test]
        public void MarkerTargetStoresTheMeshAssetNotTheSceneObject()
        {
            string folder = "Assets/M" + Guid.NewGuid().ToString("N");
            AssetDatabase.CreateFolder("Assets", folder.Substring("Assets/".Length));
            var mesh = new Mesh { name = "head" };
            AssetDatabase.CreateAsset(mesh, folder + "/head.asset");
            var go = new GameObject("head in the scene");
            go.AddComponent<MeshFilter>().sharedMesh = mesh;

            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            markers.TargetMesh = go;
            Assert.That(markers.TargetMesh, Is.SameAs(mesh), "an asset can only keep a reference to another asset");

            var sceneOnly = new GameObject("procedural");
            sceneOnly.AddComponent<MeshFilter>().sharedMesh = new Mesh();
            var e = Assert.Throws<ArgumentException>(() => markers.TargetMesh = sceneOnly);
            Assert.That(e.Message, Does.Contain("not an asset"));
            Assert.That(markers.TargetMesh, Is.SameAs(mesh), "unchanged");
        }

        [Test]
        public void OneGenerateIsOneNamedUndoGroup()
        {
            var target = RiggedTargetTests.SceneRig(RiggedTargetTests.RiggedMesh());
            var s = new GenerateSettings { OutputFolder = "Assets/Undo" + Guid.NewGuid().ToString("N"), TargetName = "face", TargetIsMesh = true, TargetIsSkinned = true, AssignToTarget = true };
            int before = Undo.GetCurrentGroup();
            OutputWriter.Save(Object.Instantiate(target.sharedMesh), s, OutputPlan.For(s, new[] { "smile" }), target);
            Assert.That(Undo.GetCurrentGroup(), Is.GreaterThan(before), "a group of its own");
            Assert.That(Undo.GetCurrentGroupName(), Is.EqualTo(OutputWriter.UndoName));
        }

        sealed class TestPipeline : RenderPipelineAsset
        {
            public Material Material;
            protected override RenderPipeline CreatePipeline() => null;
            public override Material defaultMaterial => Material;
        }

        [Test]
        public void NewObjectsUseTheRenderPipelinesDefaultMaterial()
        {
            var pipeline = ScriptableObject.CreateInstance<TestPipeline>();
            pipeline.Material = new Material(Shader.Find("Universal Render Pipeline/Lit")) { name = "Lit" };
            Assert.That(OutputWriter.DefaultMaterial(pipeline), Is.SameAs(pipeline.Material), "URP or HDRP: the pipeline's own");
            Assert.That(OutputWriter.DefaultMaterial(null).name, Is.EqualTo("Default-Material"), "built-in pipeline");
            pipeline.Material = null;
            Assert.That(OutputWriter.DefaultMaterial(pipeline).name, Is.EqualTo("Default-Material"), "a pipeline without one");
        }

        [Test]
        public void PreviewKeyLightShinesFromTheCamerasSide()
        {
            var utility = new PreviewRenderUtility();
            var orbit = new OrbitCamera();
            ExpressionPreview.Place(utility, orbit);
            var view = utility.camera.transform.forward;
            Assert.That(Vector3.Dot(utility.lights[0].transform.forward, view), Is.GreaterThan(0.8f),
                "the key light travels the way the camera looks, so it lights the side the camera sees");
            orbit.Drag(new Vector2(120f, 30f));
            ExpressionPreview.Place(utility, orbit);
            Assert.That(Vector3.Dot(utility.lights[0].transform.forward, utility.camera.transform.forward), Is.GreaterThan(0.8f), "and follows the orbit");
        }

        [Test]
        public void GenerateIsDisabledInPlayModeWithTheReason()
        {
            var s = new GenerateSettings
            {
                SourceNeutralPath = "Assets/s.obj", TargetObjPath = "Assets/t.obj",
                Shapes = { new ShapeEntry { Name = "smile", AssetPath = "Assets/smile.obj" } }, InPlayMode = true,
            };
            Assert.That(GenerateSettingsValidation.Problems(s), Has.Some.Contains("Play Mode"));
            s.InPlayMode = false;
            Assert.That(GenerateSettingsValidation.Problems(s), Is.Empty);
        }
    }
}
