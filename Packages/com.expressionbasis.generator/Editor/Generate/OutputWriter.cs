using System;
using System.Collections.Generic;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Turns a finished transfer into assets and scene objects (main thread only).</summary>
    public static class OutputWriter
    {
        public const string UndoName = "Generate Expression Basis";

        /// <summary>The target mesh with one blendshape per expression. For an OBJ target it is
        /// built from the file; for a Unity mesh target (<paramref name="unityTarget"/>, the mesh
        /// that was welded for the request) it is a copy of that mesh with everything kept
        /// (skinning, tangents, UVs, colours, its own blendshapes) and the expressions added;
        /// shapes of the same names are replaced (the window asked first).</summary>
        public static Mesh BuildMesh(TransferOutcome o, IReadOnlyList<string> names, string meshName, Mesh unityTarget = null)
        {
            if (unityTarget != null)
                return UnityMeshBuilder.CopyWithBlendShapes(unityTarget, meshName, o.TargetLayout, o.TargetPositions, o.TargetTriangles, o.Result.Shapes, names);
            var mesh = UnityMeshBuilder.CreateMesh(o.TargetLayout, meshName);
            UnityMeshBuilder.AddBlendShapes(mesh, o.TargetLayout, o.TargetPositions, o.TargetTriangles, o.Result.Shapes, names);
            return mesh;
        }

        /// <summary>The source neutral with its own expressions as blendshapes, for the side-by-side preview.</summary>
        public static Mesh BuildSourceMesh(TransferOutcome o, IReadOnlyList<string> names)
        {
            var mesh = UnityMeshBuilder.CreateMesh(o.SourceLayout, "Source (preview)");
            UnityMeshBuilder.AddBlendShapes(mesh, o.SourceLayout, o.SourcePositions, o.SourceTriangles, o.SourceShapes, names);
            mesh.hideFlags = HideFlags.DontSave;
            return mesh;
        }

        /// <summary>Saves the mesh, then gives it to the target's own SkinnedMeshRenderer
        /// (<see cref="GenerateSettings.AssignToTarget"/>, undoable) or makes the prefab and the
        /// scene object the settings ask for. The caller has already confirmed replacing existing
        /// paths and blendshapes. Returns the scene object that now shows the mesh, if any.</summary>
        /// <param name="targetRenderer">The target's SkinnedMeshRenderer, when it has one: assigned
        /// to (<see cref="GenerateSettings.AssignToTarget"/>), or else the rig whose bones and root
        /// bone skin the new object. Without one (a Mesh asset as the target, or a renderer inside
        /// a model asset), a mesh with bind poses is saved unskinned (<see cref="SkinnedTo"/>).</param>
        /// <param name="targetMaterials">The target renderer's materials (one per submesh), reused
        /// by a new scene object; null for an OBJ target (Unity's default material).</param>
        public static GameObject Save(Mesh mesh, GenerateSettings s, OutputPlan plan, SkinnedMeshRenderer targetRenderer = null, Material[] targetMaterials = null) =>
            Save(mesh, s, plan, out _, targetRenderer, targetMaterials);

        /// <inheritdoc cref="Save(Mesh, GenerateSettings, OutputPlan, SkinnedMeshRenderer, Material[])"/>
        /// <param name="asset">The Mesh asset now at the planned path: <paramref name="mesh"/>
        /// itself, or (regenerating) the asset that was already there, updated in place, in which
        /// case <paramref name="mesh"/> has been destroyed (<see cref="SaveMeshAsset"/>).</param>
        public static GameObject Save(Mesh mesh, GenerateSettings s, OutputPlan plan, out Mesh asset, SkinnedMeshRenderer targetRenderer = null, Material[] targetMaterials = null)
        {
            // One Generate is one Undo step (Undo.bindings.cs: IncrementCurrentGroup,
            // SetCurrentGroupName, CollapseUndoOperations).
            Undo.IncrementCurrentGroup();
            Undo.SetCurrentGroupName(UndoName);
            int undoGroup = Undo.GetCurrentGroup();
            EnsureFolder(s.OutputFolder);
            bool assign = s.AssignToTarget && targetRenderer != null;
            var rig = assign ? null : SkinnedTo(mesh, targetRenderer);
            asset = SaveMeshAsset(mesh, plan.MeshAssetPath);
            ImportTogether(plan.ObjPaths);
            GameObject shown = null;
            if (assign)
                shown = AssignToRenderer(targetRenderer, asset).gameObject;
            else if (s.CreatePrefab || s.AddToScene)
            {
                // A prefab asset cannot keep references to the scene's skeleton (they would be
                // lost, and the prefab skinned wrongly): with a prefab, the object is a copy of the
                // target's whole character, skeleton included.
                var go = rig != null && s.CreatePrefab
                    ? CopyCharacter(rig, asset, s.TargetName, targetMaterials)
                    : CreateCharacter(asset, s.TargetName, targetMaterials, rig);
                if (s.CreatePrefab && s.AddToScene)
                    // The scene object becomes an instance of the prefab (SaveAsPrefabAsset would
                    // leave it a plain copy that later edits of the prefab never reach).
                    PrefabUtility.SaveAsPrefabAssetAndConnect(go, plan.PrefabPath, InteractionMode.AutomatedAction);
                else if (s.CreatePrefab) PrefabUtility.SaveAsPrefabAsset(go, plan.PrefabPath);
                if (s.AddToScene) { Undo.RegisterCreatedObjectUndo(go, UndoName); shown = go; }
                else Object.DestroyImmediate(go);
            }
            AssetDatabase.SaveAssets();
            Undo.CollapseUndoOperations(undoGroup);
            return shown;
        }

        /// <summary>The renderer whose bones will skin a new object showing <paramref name="mesh"/>:
        /// <paramref name="rig"/>, when it is a scene object with one bone per bind pose. Otherwise,
        /// when the mesh has bind poses, they and its bone weights are cleared: a SkinnedMeshRenderer
        /// with bind poses but no matching <c>bones</c> logs "Bones do not match bindpose" and
        /// draws the mesh wrongly. Returns null then.</summary>
        public static SkinnedMeshRenderer SkinnedTo(Mesh mesh, SkinnedMeshRenderer rig)
        {
            int bindposes = mesh.bindposes.Length;
            if (rig != null && !EditorUtility.IsPersistent(rig) && bindposes > 0 && rig.bones.Length == bindposes) return rig;
            if (bindposes > 0 || mesh.GetBonesPerVertex().Length > 0)
            {
                mesh.bindposes = new Matrix4x4[0];
                mesh.boneWeights = new BoneWeight[0];
            }
            return null;
        }

        /// <summary>Saves <paramref name="mesh"/> as the asset at <paramref name="path"/> and returns
        /// the asset. When a Mesh asset is already there (a regeneration), its data is replaced in
        /// place (EditorUtility.CopySerialized; its name is kept) and <paramref name="mesh"/> is
        /// destroyed: AssetDatabase.CreateAsset would delete that asset first ("If an asset already
        /// exists at path it will be deleted prior to creating a new asset", Scripting Reference),
        /// and every renderer, prefab and scene that used it would lose its mesh. Anything else at
        /// the path is replaced by CreateAsset (the window asked first).</summary>
        public static Mesh SaveMeshAsset(Mesh mesh, string path)
        {
            var existing = AssetDatabase.LoadAssetAtPath<Mesh>(path);
            if (existing == null)
            {
                AssetDatabase.CreateAsset(mesh, path);
                return mesh;
            }
            if (ReferenceEquals(existing, mesh)) return mesh;
            string name = existing.name;
            EditorUtility.CopySerialized(mesh, existing);
            existing.name = name;
            EditorUtility.SetDirty(existing);
            Object.DestroyImmediate(mesh);
            return existing;
        }

        /// <summary>Imports the files in one batch (AssetDatabase.StartAssetEditing …
        /// StopAssetEditing, closed even when an import throws) instead of one refresh each.</summary>
        public static void ImportTogether(IReadOnlyCollection<string> paths) =>
            ImportTogether(paths, AssetDatabase.StartAssetEditing, AssetDatabase.ImportAsset, AssetDatabase.StopAssetEditing);

        /// <summary><see cref="ImportTogether(IReadOnlyCollection{string})"/> with the three calls given (for tests).</summary>
        public static void ImportTogether(IReadOnlyCollection<string> paths, Action start, Action<string> import, Action stop)
        {
            if (paths.Count == 0) return;
            start();
            try
            {
                foreach (var p in paths) import(p);
            }
            finally
            {
                stop();
            }
        }

        /// <summary>Puts <paramref name="mesh"/> on the artist's own renderer, keeping its bones,
        /// root bone and materials, and adds (or refreshes) its <see cref="ExpressionBasisPlayer"/>;
        /// one Undo step restores the old mesh.</summary>
        public static ExpressionBasisPlayer AssignToRenderer(SkinnedMeshRenderer renderer, Mesh mesh)
        {
            Undo.RecordObject(renderer, UndoName);
            renderer.sharedMesh = mesh;
            EditorUtility.SetDirty(renderer);
            var player = renderer.GetComponent<ExpressionBasisPlayer>();
            if (player == null)
            {
                player = renderer.gameObject.AddComponent<ExpressionBasisPlayer>();
                Undo.RegisterCreatedObjectUndo(player, UndoName);
            }
            else Undo.RecordObject(player, UndoName);
            player.Refresh();
            EditorUtility.SetDirty(player);
            return player;
        }

        /// <summary>A new object with a SkinnedMeshRenderer showing <paramref name="mesh"/> (one
        /// material per submesh: <paramref name="materials"/> where it has one for that submesh,
        /// else Unity's default material) and an <see cref="ExpressionBasisPlayer"/>.</summary>
        /// <param name="rig">The target's renderer whose <c>bones</c> and <c>rootBone</c> skin the new
        /// object (<see cref="SkinnedTo"/>), or null for an unskinned mesh.</param>
        public static GameObject CreateCharacter(Mesh mesh, string name, Material[] materials = null, SkinnedMeshRenderer rig = null)
        {
            var go = new GameObject((string.IsNullOrEmpty(name) ? "Target" : name) + " (Expression Basis)");
            var smr = go.AddComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            if (rig != null)
            {
                smr.bones = rig.bones;
                smr.rootBone = rig.rootBone;
            }
            smr.sharedMaterials = MaterialSlots.For(mesh.subMeshCount, materials, DefaultMaterial());
            go.AddComponent<ExpressionBasisPlayer>().Refresh();
            return go;
        }

        /// <summary>A copy of the character <paramref name="rig"/> belongs to (its root, with every
        /// child: Object.Instantiate remaps the bones to the copy's), whose copy of
        /// <paramref name="rig"/> shows <paramref name="mesh"/> with one material per submesh and
        /// has an <see cref="ExpressionBasisPlayer"/>. Returns the copy's root.</summary>
        public static GameObject CopyCharacter(SkinnedMeshRenderer rig, Mesh mesh, string name, Material[] materials = null)
        {
            var root = rig.transform.root;
            // The renderer's place below the root, child index by child index.
            var path = new List<int>();
            for (var t = rig.transform; t != root; t = t.parent)
            {
                var p = t.parent;
                int i = 0;
                while (p.GetChild(i) != t) i++;
                path.Insert(0, i);
            }
            var copy = Object.Instantiate(root.gameObject);
            copy.name = (string.IsNullOrEmpty(name) ? "Target" : name) + " (Expression Basis)";
            var face = copy.transform;
            foreach (int i in path) face = face.GetChild(i);
            var smr = face.GetComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            smr.sharedMaterials = MaterialSlots.For(mesh.subMeshCount, materials, DefaultMaterial());
            var player = smr.GetComponent<ExpressionBasisPlayer>();
            if (player == null) player = smr.gameObject.AddComponent<ExpressionBasisPlayer>();
            player.Refresh();
            return copy;
        }

        /// <summary>The active render pipeline's default material (GraphicsSettings.currentRenderPipeline).</summary>
        public static Material DefaultMaterial() => DefaultMaterial(UnityEngine.Rendering.GraphicsSettings.currentRenderPipeline);

        /// <summary>The default material of <paramref name="pipeline"/> (RenderPipelineAsset.defaultMaterial:
        /// URP's and HDRP's Lit), else the built-in pipeline's Default-Material, which draws
        /// magenta under URP and HDRP.</summary>
        public static Material DefaultMaterial(UnityEngine.Rendering.RenderPipelineAsset pipeline)
        {
            var own = pipeline != null ? pipeline.defaultMaterial : null;
            return own != null ? own : AssetDatabase.GetBuiltinExtraResource<Material>("Default-Material.mat");
        }

        /// <summary>Creates Assets/a/b/... one level at a time, as AssetDatabase requires.</summary>
        public static void EnsureFolder(string folder)
        {
            var parts = folder.Replace('\\', '/').TrimEnd('/').Split('/');
            string path = parts[0];
            for (int i = 1; i < parts.Length; i++)
            {
                string next = path + "/" + parts[i];
                if (!AssetDatabase.IsValidFolder(next)) AssetDatabase.CreateFolder(path, parts[i]);
                path = next;
            }
        }
    }
}
