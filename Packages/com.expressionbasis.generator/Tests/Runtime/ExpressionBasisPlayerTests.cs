using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    public class ExpressionBasisPlayerTests
    {
        static SkinnedMeshRenderer Character(params string[] shapes)
        {
            var mesh = new Mesh();
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0) });
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            foreach (var s in shapes) mesh.AddBlendShapeFrame(s, 100f, new Vector3[3], null, null);
            var go = new GameObject("character");
            var smr = go.AddComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            return smr;
        }

        [Test]
        public void ListsBlendShapesByName()
        {
            var smr = Character("smile", "blink");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            Assert.That(player.Expressions, Has.Count.EqualTo(2));
            Assert.That(player.Expressions[1].Name, Is.EqualTo("blink"));
        }

        [Test]
        public void SetWeightMapsNameToIndexAndClamps()
        {
            var smr = Character("smile", "blink");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            Assert.That(player.SetWeight("blink", 40f), Is.True);
            Assert.That(smr.GetBlendShapeWeight(1), Is.EqualTo(40f));
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(0f));
            Assert.That(player.SetWeight("SMILE", 250f), Is.True, "names also match ignoring case");
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(100f));
            Assert.That(player.SetWeight("frown", 10f), Is.False);
        }

        [Test]
        public void ApplyExpressionSetsTheMixAndZeroesTheRest()
        {
            var smr = Character("smile", "blink", "jaw");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            player.SetWeight("jaw", 80f);
            var unknown = player.ApplyExpression(new Dictionary<string, float> { ["smile"] = 60f, ["blink"] = 30f, ["pout"] = 10f });
            Assert.That(unknown, Is.EqualTo(new[] { "pout" }));
            Assert.That(new[] { smr.GetBlendShapeWeight(0), smr.GetBlendShapeWeight(1), smr.GetBlendShapeWeight(2) }, Is.EqualTo(new[] { 60f, 30f, 0f }));
            player.ResetWeights();
            Assert.That(new[] { smr.GetBlendShapeWeight(0), smr.GetBlendShapeWeight(1), smr.GetBlendShapeWeight(2) }, Is.All.EqualTo(0f));
        }

        [Test]
        public void ExactNameWinsOverCaseInsensitiveMatch()
        {
            var smr = Character("Smile", "smile");
            var map = new BlendShapeWeightMap(smr.sharedMesh);
            Assert.That(map.IndexOf("smile"), Is.EqualTo(1));
            Assert.That(map.IndexOf("SMILE"), Is.EqualTo(0));
            Assert.That(BlendShapeWeightMap.Clamp(float.NaN), Is.EqualTo(0f));
        }

        [Test]
        public void PlayerDrivesShapesByNameAfterTheListIsReordered()
        {
            var smr = Character("smile", "blink", "jaw");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            var field = typeof(ExpressionBasisPlayer).GetField("expressions", BindingFlags.Instance | BindingFlags.NonPublic);
            Assert.That(field.GetCustomAttribute<NonReorderableAttribute>(), Is.Not.Null, "the inspector does not offer to reorder");

            // What the inspector's serialization could do: reorder the rows, then move a slider.
            var list = (List<ExpressionWeight>)field.GetValue(player);
            list.Reverse(); // jaw, blink, smile
            list[0].Weight = 70f;
            typeof(ExpressionBasisPlayer).GetMethod("OnValidate", BindingFlags.Instance | BindingFlags.NonPublic).Invoke(player, null);
            Assert.That(new[] { smr.GetBlendShapeWeight(0), smr.GetBlendShapeWeight(1), smr.GetBlendShapeWeight(2) }, Is.EqualTo(new[] { 0f, 0f, 70f }));

            Assert.That(player.SetWeight("smile", 40f), Is.True);
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(40f));
            Assert.That(player.GetWeight("jaw"), Is.EqualTo(70f));
            player.ApplyExpression(new Dictionary<string, float> { ["blink"] = 20f });
            Assert.That(new[] { smr.GetBlendShapeWeight(0), smr.GetBlendShapeWeight(1), smr.GetBlendShapeWeight(2) }, Is.EqualTo(new[] { 0f, 20f, 0f }));

            // A deleted row comes back (weights kept by name), and its shape is driven again.
            list = (List<ExpressionWeight>)field.GetValue(player);
            list.RemoveAt(list.FindIndex(e => e.Name == "smile"));
            typeof(ExpressionBasisPlayer).GetMethod("OnValidate", BindingFlags.Instance | BindingFlags.NonPublic).Invoke(player, null);
            Assert.That(player.Expressions.Select(e => e.Name), Is.EquivalentTo(new[] { "smile", "blink", "jaw" }));
            Assert.That(player.GetWeight("blink"), Is.EqualTo(20f));
        }

        static void Send(ExpressionBasisPlayer player, string message) =>
            typeof(ExpressionBasisPlayer).GetMethod(message, BindingFlags.Instance | BindingFlags.NonPublic).Invoke(player, null);

        [Test]
        public void PlayerLeavesWeightsThatOtherScriptsSetUntilItsOwnChange()
        {
            var smr = Character("smile", "blink");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            player.SetWeight("smile", 40f);
            smr.SetBlendShapeWeight(0, 75f); // an Animator or another script drives the shape
            Send(player, "Update");
            Send(player, "OnValidate");
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(75f), "the player does not push a weight it did not change");

            var list = (List<ExpressionWeight>)typeof(ExpressionBasisPlayer).GetField("expressions", BindingFlags.Instance | BindingFlags.NonPublic).GetValue(player);
            list[0].Weight = 10f; // the inspector's slider moves
            Send(player, "OnValidate");
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(10f), "its own change is applied");
            smr.SetBlendShapeWeight(1, 55f);
            Send(player, "Update");
            Assert.That(smr.GetBlendShapeWeight(1), Is.EqualTo(55f));

            player.ResetWeights();
            Assert.That(smr.GetBlendShapeWeight(1), Is.EqualTo(0f), "an explicit reset shows the neutral");
        }

    
        [Test]
        public void NewPlayerKeepsTheWeightsTheArtistSetOnTheRenderer()
        {
            var smr = Character("smile", "blink");
            smr.SetBlendShapeWeight(0, 30f);
            smr.SetBlendShapeWeight(1, 80f);
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            Assert.That(smr.GetBlendShapeWeight(0), Is.EqualTo(30f), "not overwritten with 0");
            Assert.That(smr.GetBlendShapeWeight(1), Is.EqualTo(80f));
            Assert.That(player.GetWeight("smile"), Is.EqualTo(30f), "the sliders start where the renderer is");
            Assert.That(player.GetWeight("blink"), Is.EqualTo(80f));
        }

        [Test]
        public void UpdateAllocatesNothing()
        {
            var smr = Character("smile", "blink", "jaw");
            var player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            player.SetWeight("jaw", 20f);
            var update = (System.Action)System.Delegate.CreateDelegate(typeof(System.Action), player,
                typeof(ExpressionBasisPlayer).GetMethod("Update", BindingFlags.Instance | BindingFlags.NonPublic));
            update(); // warm up
            // The fewest bytes over five runs of 100 frames: a frame that allocates shows in every
            // run, while the runtime's own once-only work on this thread (.NET's tiered compilation
            // counts a method's calls, then allocates a few bytes as it queues the faster code)
            // shows in one, when the machine is slow enough for counting to start mid-test.
            long fewest = long.MaxValue;
            for (int run = 0; run < 5; run++)
            {
                long before = System.GC.GetAllocatedBytesForCurrentThread();
                for (int i = 0; i < 100; i++) update();
                fewest = System.Math.Min(fewest, System.GC.GetAllocatedBytesForCurrentThread() - before);
            }
            Assert.That(fewest, Is.EqualTo(0), "bytes allocated by 100 frames (the fewest of five runs)");
        }
}
}
