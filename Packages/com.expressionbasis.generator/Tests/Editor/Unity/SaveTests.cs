using System;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>What Generate's Save does to a project: a regenerated Mesh asset is the same object
    /// (references to it keep working), and a prefab made with a scene object stays linked to it.</summary>
    public class SaveTests
    {
        static Mesh Result(float smile, params string[] more)
        {
            var mesh = new Mesh { name = "head Expression Basis" };
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0) });
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            mesh.AddBlendShapeFrame("smile", 100f, new[] { new Vector3(0, smile, 0), Vector3.zero, Vector3.zero }, null, null);
            foreach (var m in more) mesh.AddBlendShapeFrame(m, 100f, new Vector3[3], null, null);
            return mesh;
        }

        static GenerateSettings Settings(bool prefab, bool scene) => new GenerateSettings
        {
            SourceNeutralPath = "Assets/s.obj", TargetObjPath = "Assets/head.obj", TargetName = "head",
            OutputFolder = "Assets/Save" + Guid.NewGuid().ToString("N"), CreatePrefab = prefab, AddToScene = scene,
        };

        [Test]
        public void RegeneratingUpdatesTheMeshAssetInPlace()
        {
            var s = Settings(prefab: false, scene: true);
            var plan = OutputPlan.For(s, new[] { "smile", "jaw" });
            var first = Result(1f);
            var smr = OutputWriter.Save(first, s, plan).GetComponent<SkinnedMeshRenderer>();
            Assert.That(smr.sharedMesh, Is.SameAs(first));

            var second = Result(2f, "jaw");
            OutputWriter.Save(second, s, plan, out var asset);
            Assert.That(asset, Is.SameAs(first), "Save hands back the asset it updated");
            Assert.That(second == null, Is.True, "the temporary mesh is destroyed");
            Assert.That(smr.sharedMesh == null, Is.False, "the first scene object still has its mesh (CreateAsset would have deleted it)");
            Assert.That(AssetDatabase.LoadAssetAtPath<Mesh>(plan.MeshAssetPath), Is.SameAs(first), "the asset is the same object");
            Assert.That(first.blendShapeCount, Is.EqualTo(2), "with the new data");
            var d = new Vector3[3];
            first.GetBlendShapeFrameVertices(0, 0, d, null, null);
            Assert.That(d[0].y, Is.EqualTo(2f));
            Assert.That(first.name, Is.EqualTo("head Expression Basis"));
        }

        [Test]
        public void PrefabMadeWithASceneObjectKeepsItLinked()
        {
            var s = Settings(prefab: true, scene: true);
            var plan = OutputPlan.For(s, new[] { "smile" });
            var shown = OutputWriter.Save(Result(1f), s, plan);
            Assert.That(AssetDatabase.LoadAssetAtPath<GameObject>(plan.PrefabPath), Is.Not.Null);
            Assert.That(PrefabUtility.IsPartOfPrefabInstance(shown), Is.True, "the scene object is an instance of the new prefab");

            var alone = Settings(prefab: true, scene: false);
            var alonePlan = OutputPlan.For(alone, new[] { "smile" });
            Assert.That(OutputWriter.Save(Result(1f), alone, alonePlan), Is.Null, "no scene object asked for");
            Assert.That(AssetDatabase.LoadAssetAtPath<GameObject>(alonePlan.PrefabPath), Is.Not.Null);
        }
    }
}
