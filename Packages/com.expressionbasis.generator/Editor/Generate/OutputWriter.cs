using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Turns a finished transfer into assets and scene objects (main thread only).</summary>
    public static class OutputWriter
    {
        /// <summary>The target mesh with one blendshape per expression.</summary>
        public static Mesh BuildMesh(TransferOutcome o, IReadOnlyList<string> names, string meshName)
        {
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

        /// <summary>Saves the mesh, then the prefab and the scene object the settings ask for.
        /// The caller has already confirmed replacing existing paths.</summary>
        public static void Save(Mesh mesh, GenerateSettings s, OutputPlan plan)
        {
            EnsureFolder(s.OutputFolder);
            // CreateAsset replaces an asset already at the path; the window asked first.
            AssetDatabase.CreateAsset(mesh, plan.MeshAssetPath);
            foreach (var obj in plan.ObjPaths) AssetDatabase.ImportAsset(obj);
            if (s.CreatePrefab || s.AddToScene)
            {
                var go = CreateCharacter(mesh, s.TargetName);
                if (s.CreatePrefab) PrefabUtility.SaveAsPrefabAsset(go, plan.PrefabPath);
                if (s.AddToScene) Undo.RegisterCreatedObjectUndo(go, "Generate Expression Basis");
                else Object.DestroyImmediate(go);
            }
            AssetDatabase.SaveAssets();
        }

        static GameObject CreateCharacter(Mesh mesh, string name)
        {
            var go = new GameObject((string.IsNullOrEmpty(name) ? "Target" : name) + " (Expression Basis)");
            var smr = go.AddComponent<SkinnedMeshRenderer>();
            smr.sharedMesh = mesh;
            smr.sharedMaterial = AssetDatabase.GetBuiltinExtraResource<Material>("Default-Material.mat");
            go.AddComponent<ExpressionBasisPlayer>().Refresh();
            return go;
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
