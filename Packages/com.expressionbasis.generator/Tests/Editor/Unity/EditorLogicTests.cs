using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    public class EditorLogicTests
    {
        [Test]
        public void DroppingManyAssetsAddsEachObjOnceNamedByItsStem()
        {
            var list = new ShapeList(new List<ShapeEntry>());
            int added = list.AddPaths(new[] { "Assets/In/smile.obj", "Assets/In/notes.txt", "Assets/In/Blink.OBJ", "Assets/In/neutral.obj" },
                                      new HashSet<string> { "Assets/In/neutral.obj" });
            Assert.That(added, Is.EqualTo(2));
            Assert.That(list.AddPaths(new[] { "Assets/In/smile.obj" }), Is.EqualTo(0));
            Assert.That(list.Entries.Select(e => e.Name), Is.EqualTo(new[] { "smile", "Blink" }));
        }

        [Test]
        public void ListReordersAndRemoves()
        {
            var list = new ShapeList(new List<ShapeEntry>());
            list.AddPaths(new[] { "a.obj", "b.obj", "c.obj" });
            list.Move(2, -1);
            Assert.That(list.Entries.Select(e => e.Name), Is.EqualTo(new[] { "a", "c", "b" }));
            list.Move(0, -1); // no-op at the top
            list.RemoveAt(1);
            Assert.That(list.Entries.Select(e => e.Name), Is.EqualTo(new[] { "a", "b" }));
        }

        static GenerateSettings Ready() => new GenerateSettings
        {
            SourceNeutralPath = "Assets/s.obj",
            Shapes = new List<ShapeEntry> { new ShapeEntry { Name = "smile", AssetPath = "Assets/smile.obj" } },
            TargetObjPath = "Assets/t.obj",
            SourceVertexCount = 100,
            TargetVertexCount = 100,
        };

        [Test]
        public void ReadySettingsHaveNoProblems() => Assert.That(GenerateSettingsValidation.Problems(Ready()), Is.Empty);

        [Test]
        public void MarkersAreRequiredWhenCountsDifferAndTheReasonSaysWhy()
        {
            var s = Ready();
            s.TargetVertexCount = 80;
            var problems = GenerateSettingsValidation.Problems(s);
            Assert.That(problems, Has.Count.EqualTo(1));
            Assert.That(problems[0], Does.Contain("markers are required").And.Contain("100").And.Contain("80"));
            s.HasMarkers = true;
            Assert.That(GenerateSettingsValidation.Problems(s), Is.Empty);
        }

        [Test]
        public void OutputFolderMustBeUnderAssets()
        {
            Assert.That(GenerateSettingsValidation.IsUnderAssets("Assets"), Is.True);
            Assert.That(GenerateSettingsValidation.IsUnderAssets("Assets/Faces/"), Is.True);
            Assert.That(GenerateSettingsValidation.IsUnderAssets("Packages/x"), Is.False);
            Assert.That(GenerateSettingsValidation.IsUnderAssets("Assets/../ProjectSettings"), Is.False);
            Assert.That(GenerateSettingsValidation.IsUnderAssets("AssetsX"), Is.False);
        }

        [Test]
        public void DuplicateShapeNamesAreAProblem()
        {
            var s = Ready();
            s.Shapes.Add(new ShapeEntry { Name = "Smile", AssetPath = "Assets/other/Smile.obj" });
            Assert.That(GenerateSettingsValidation.Problems(s).Single(), Does.Contain("'Smile'"));
        }

        [Test]
        public void PlanListsEveryOutputAndItsConflicts()
        {
            var s = Ready();
            s.TargetName = "Hero";
            s.WriteObjs = true;
            var plan = OutputPlan.For(s, new[] { "smile", "a/b" });
            Assert.That(plan.AllPaths(), Is.EqualTo(new[]
            {
                "Assets/ExpressionBasis/Hero_ExpressionBasis.asset", "Assets/ExpressionBasis/Hero_ExpressionBasis.prefab",
                "Assets/ExpressionBasis/Hero_smile.obj", "Assets/ExpressionBasis/Hero_a_b.obj",
            }));
            Assert.That(plan.Conflicts(p => p.EndsWith(".prefab")), Is.EqualTo(new[] { "Assets/ExpressionBasis/Hero_ExpressionBasis.prefab" }));
        }

        [Test]
        public void BatchArgumentsAreWhatFollowsUnitysOwnFlags()
        {
            var unity = new[] { "Unity", "-batchmode", "-quit", "-projectPath", "/p", "-executeMethod", "ExpressionBasis.Unity.EditorTools.BatchMode.Generate",
                                "--source-neutral", "s.obj", "--source-shapes", "a.obj", "b.obj", "--target-neutral", "t.obj", "--out", "o" };
            Assert.That(BatchArguments.Extract(unity), Is.EqualTo(new[] { "generate", "--source-neutral", "s.obj", "--source-shapes", "a.obj", "b.obj", "--target-neutral", "t.obj", "--out", "o" }));
            Assert.That(BatchArguments.Extract(new[] { "Unity", "-batchmode" }), Is.Null);
            Assert.That(BatchArguments.Extract(new[] { "Unity", "--", "--quiet" }), Is.EqualTo(new[] { "generate", "--quiet" }));
            var parsed = Pipeline.CommandLine.ParseGenerate(BatchArguments.Extract(unity).Skip(1).ToList());
            Assert.That(parsed.SourceShapes, Is.EqualTo(new[] { "a.obj", "b.obj" }));
        }

        [Test]
        public void PickerTakesTheNearestVertexAlongTheRay()
        {
            var vertices = new[] { new Vector3(0, 0, 5), new Vector3(0, 0, 2), new Vector3(1, 0, 1), new Vector3(0, 0, -1) };
            var ray = new Ray(Vector3.zero, new Vector3(0, 0, 1));
            Assert.That(VertexPicker.Pick(vertices, Vector3.zero, ray, 0.1f, out float depth), Is.EqualTo(1));
            Assert.That(depth, Is.EqualTo(2f).Within(1e-6f));
            Assert.That(VertexPicker.Pick(vertices, new Vector3(5, 0, 0), ray, 0.1f, out _), Is.EqualTo(-1), "the offset moves the mesh off the ray");
        }

        [Test]
        public void TargetResolverFindsTheMeshBehindSceneObjects()
        {
            var mesh = new Mesh();
            var go = new GameObject("t");
            go.AddComponent<SkinnedMeshRenderer>().sharedMesh = mesh;
            Assert.That(TargetResolver.MeshOf(go), Is.SameAs(mesh));
            Assert.That(TargetResolver.MeshOf(go.GetComponent<SkinnedMeshRenderer>()), Is.SameAs(mesh));
            Assert.That(TargetResolver.MeshOf(new GameObject("empty")), Is.Null);
        }
    }
}
