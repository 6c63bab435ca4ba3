using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using Unity.Collections;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>A rigged Unity mesh as the target: its copy keeps everything, a new renderer is
    /// skinned by the target's bones (or the copy is saved unskinned when there is no rig), the
    /// target's renderer is offered for "assign" only in a scene, and a character's face renderer
    /// is found below its root.</summary>
    public class RiggedTargetTests
    {
        const int Bones = 6;

        /// <summary>Four vertices in two submeshes, four UV channels, colours, tangents, six bind
        /// poses, five bone influences per vertex, and a blendshape of its own.</summary>
        internal static Mesh RiggedMesh()
        {
            var mesh = new Mesh { name = "face" };
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(1, 1, 0) });
            mesh.subMeshCount = 2;
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            mesh.SetTriangles(new[] { 2, 1, 3 }, 1);
            for (int c = 0; c < 4; c++)
                mesh.SetUVs(c, Enumerable.Range(0, 4).Select(i => new Vector2(c, i)).ToList());
            mesh.colors = Enumerable.Range(0, 4).Select(i => new Color(i / 4f, 0.5f, 1f, 1f)).ToArray();
            mesh.tangents = Enumerable.Range(0, 4).Select(i => new Vector4(1, 0, 0, i % 2 == 0 ? 1 : -1)).ToArray();
            mesh.bindposes = Enumerable.Range(0, Bones).Select(_ => Matrix4x4.identity).ToArray();
            var perVertex = Enumerable.Repeat((byte)5, 4).ToArray();
            var weights = new List<BoneWeight1>();
            for (int v = 0; v < 4; v++)
                for (int b = 0; b < 5; b++) weights.Add(new BoneWeight1 { boneIndex = (v + b) % Bones, weight = (5 - b) / 15f });
            var counts = new NativeArray<byte>(perVertex, Allocator.Temp);
            var all = new NativeArray<BoneWeight1>(weights.ToArray(), Allocator.Temp);
            mesh.SetBoneWeights(counts, all);
            counts.Dispose();
            all.Dispose();
            mesh.AddBlendShapeFrame("blink", 100f, Enumerable.Repeat(new Vector3(0, 0, 1), 4).ToArray(), null, null);
            return mesh;
        }

        /// <summary>A scene character: a root with a skeleton of <see cref="Bones"/> bones and the
        /// face's SkinnedMeshRenderer on a child.</summary>
        internal static SkinnedMeshRenderer SceneRig(Mesh mesh)
        {
            var root = new GameObject("character");
            var bones = new Transform[Bones];
            for (int b = 0; b < Bones; b++)
            {
                bones[b] = new GameObject("bone" + b).transform;
                bones[b].SetParent(b == 0 ? root.transform : bones[b - 1]);
            }
            var face = new GameObject("face");
            face.transform.SetParent(root.transform);
            var smr = face.AddComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            smr.bones = bones;
            smr.rootBone = bones[0];
            return smr;
        }

        static GenerateSettings Settings(bool assign) => new GenerateSettings
        {
            SourceNeutralPath = "Assets/s.obj", TargetIsMesh = true, TargetIsSkinned = true, AssignToTarget = assign,
            TargetName = "face", OutputFolder = "Assets/Rig" + Guid.NewGuid().ToString("N"), CreatePrefab = false, AddToScene = true,
        };

        static Mesh Result(Mesh target)
        {
            var welded = MeshWelder.Weld(target);
            var moved = welded.Positions.Select(p => p + new ExpressionBasis.Geometry.Vec3(0, 0.1, 0)).ToArray();
            return UnityMeshBuilder.CopyWithBlendShapes(target, "face Expression Basis", welded.Layout, welded.Positions, welded.Triangles,
                new[] { moved }, new[] { "smile" });
        }

        [Test]
        public void CopyOfARiggedTargetKeepsItsSkinningAndEveryChannel()
        {
            var target = RiggedMesh();
            var copy = Result(target);
            Assert.That(copy.bindposes, Has.Length.EqualTo(Bones));
            Assert.That(copy.GetBonesPerVertex().ToArray(), Is.EqualTo(target.GetBonesPerVertex().ToArray()), "five influences per vertex kept");
            Assert.That(copy.GetAllBoneWeights().ToArray(), Is.EqualTo(target.GetAllBoneWeights().ToArray()));
            for (int c = 0; c < 4; c++)
            {
                var a = new List<Vector2>();
                var b = new List<Vector2>();
                target.GetUVs(c, a);
                copy.GetUVs(c, b);
                Assert.That(b, Is.EqualTo(a), "UV channel " + c);
            }
            Assert.That(copy.colors, Is.EqualTo(target.colors));
            Assert.That(copy.tangents, Is.EqualTo(target.tangents));
            Assert.That(copy.subMeshCount, Is.EqualTo(2));
            Assert.That(copy.GetTriangles(1), Is.EqualTo(target.GetTriangles(1)));
            Assert.That(Enumerable.Range(0, copy.blendShapeCount).Select(copy.GetBlendShapeName), Is.EqualTo(new[] { "blink", "smile" }));
        }

        [Test]
        public void NewRendererForARiggedTargetIsSkinnedByItsBones()
        {
            var target = SceneRig(RiggedMesh());
            var s = Settings(assign: false);
            var plan = OutputPlan.For(s, new[] { "smile" });
            var shown = OutputWriter.Save(Result(target.sharedMesh), s, plan, target, target.sharedMaterials);
            var smr = shown.GetComponent<SkinnedMeshRenderer>();
            Assert.That(smr, Is.Not.SameAs(target));
            Assert.That(smr.bones, Has.Length.EqualTo(smr.sharedMesh.bindposes.Length), "one bone per bind pose (else Unity logs \"Bones do not match bindpose\")");
            Assert.That(smr.bones, Is.EqualTo(target.bones), "the target's own skeleton");
            Assert.That(smr.rootBone, Is.SameAs(target.rootBone));
            Assert.That(smr.sharedMesh.GetBonesPerVertex().Length, Is.EqualTo(4), "bone weights kept");
        }

        [Test]
        public void PrefabOfARiggedTargetCarriesItsOwnSkeleton()
        {
            // A prefab asset cannot keep references to the scene's skeleton: it gets a copy of the
            // target's character, whose face renderer has the new mesh and the copy's bones.
            var target = SceneRig(RiggedMesh());
            var s = Settings(assign: false);
            s.CreatePrefab = true;
            var plan = OutputPlan.For(s, new[] { "smile" });
            var shown = OutputWriter.Save(Result(target.sharedMesh), s, plan, out var asset, target, target.sharedMaterials);
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(plan.PrefabPath);
            var face = prefab.GetComponentsInChildren<SkinnedMeshRenderer>().Single();
            Assert.That(face.sharedMesh, Is.SameAs(asset));
            Assert.That(face.bones, Has.Length.EqualTo(asset.bindposes.Length));
            Assert.That(face.bones, Has.All.Not.Null, "every bone is inside the prefab");
            Assert.That(face.bones.Select(b => b.root.gameObject), Is.All.SameAs(prefab));
            Assert.That(face.rootBone, Is.Not.Null);
            Assert.That(face.GetComponent<ExpressionBasisPlayer>(), Is.Not.Null);

            var sceneFace = shown.GetComponentsInChildren<SkinnedMeshRenderer>().Single();
            Assert.That(sceneFace.sharedMesh, Is.SameAs(asset));
            Assert.That(sceneFace.bones.Select(b => b.root), Is.All.SameAs(shown.transform), "the scene object has its own skeleton too");
            Assert.That(PrefabUtility.IsPartOfPrefabInstance(shown), Is.True);
            Assert.That(target.sharedMesh, Is.Not.SameAs(asset), "the target is not changed");
        }

        [Test]
        public void MeshTargetWithoutARigIsSavedUnskinned()
        {
            // An FBX's Mesh asset as the target: bind poses and weights, but no renderer and no bones.
            var s = Settings(assign: false);
            s.TargetIsSkinned = false;
            var plan = OutputPlan.For(s, new[] { "smile" });
            var shown = OutputWriter.Save(Result(RiggedMesh()), s, plan, out var asset);
            var smr = shown.GetComponent<SkinnedMeshRenderer>();
            Assert.That(asset.bindposes, Is.Empty, "no rig to skin it: the bind poses are cleared");
            Assert.That(asset.GetBonesPerVertex().Length, Is.EqualTo(0), "and the bone weights");
            Assert.That(smr.bones, Has.Length.EqualTo(asset.bindposes.Length));
            Assert.That(asset.blendShapeCount, Is.EqualTo(2), "the blendshapes stay");
        }

        [Test]
        public void AssignIsOfferedOnlyForSceneObjects()
        {
            var scene = SceneRig(RiggedMesh());
            Assert.That(TargetResolver.AssignableRendererOf(scene), Is.SameAs(scene));
            Assert.That(TargetResolver.AssignableRendererOf(scene.gameObject), Is.SameAs(scene));

            // The same renderer inside an imported model (a child of an FBX in the Project window).
            var model = SceneRig(RiggedMesh());
            string folder = "Assets/Models" + Guid.NewGuid().ToString("N");
            AssetDatabase.CreateFolder("Assets", folder.Substring("Assets/".Length));
            AssetDatabase.CreateAsset(model.transform.root.gameObject, folder + "/character.fbx");
            Assert.That(EditorUtility.IsPersistent(model), Is.True);
            Assert.That(TargetResolver.AssignableRendererOf(model), Is.Null, "changes to an imported model are not kept");
            Assert.That(TargetResolver.AssignableRendererOf(model.gameObject), Is.Null);
        }

        [Test]
        public void FaceRendererIsFoundBelowACharactersRoot()
        {
            var face = SceneRig(RiggedMesh());
            var root = face.transform.root.gameObject;
            Assert.That(TargetResolver.RenderersBelow(root), Is.EqualTo(new[] { face }));
            Assert.That(TargetResolver.Pick(root, 0), Is.SameAs(face), "one renderer below: that one");
            Assert.That(TargetResolver.MeshOf(TargetResolver.Pick(root, 0)), Is.SameAs(face.sharedMesh));

            var body = new GameObject("body");
            body.transform.SetParent(root.transform);
            var bodyRenderer = body.AddComponent<SkinnedMeshRenderer>();
            bodyRenderer.sharedMesh = RiggedMesh();
            Assert.That(TargetResolver.RenderersBelow(root), Is.EqualTo(new[] { face, bodyRenderer }));
            Assert.That(TargetResolver.Pick(root, 1), Is.SameAs(bodyRenderer), "several: the one picked");
            Assert.That(TargetResolver.Pick(face, 1), Is.SameAs(face), "a renderer is itself");
        }
    }
}
