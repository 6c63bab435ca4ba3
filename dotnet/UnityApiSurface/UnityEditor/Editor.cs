using System;
using System.Collections.Generic;
using UnityEngine;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // Editor-only API. Outside the editor nothing can be drawn or saved, so these either do
    // nothing or throw NotSupportedException; they exist so that the editor glue compiles
    // against the exact signatures. AssetDatabase keeps an in-memory table so that the output
    // planning (never overwrite without asking) can be tested.

    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)]
    public sealed class MenuItem : Attribute
    {
        public MenuItem(string itemName) : this(itemName, false, 1000) { }
        public MenuItem(string itemName, bool isValidateFunction, int priority) { }
    }

    public class EditorWindow : ScriptableObject
    {
        public static T GetWindow<T>() where T : EditorWindow => CreateInstance<T>();
        public static T GetWindow<T>(string title) where T : EditorWindow => CreateInstance<T>();
        public void Repaint() { }
        public void Close() { }
    }

    public enum MessageType { None = 0, Info = 1, Warning = 2, Error = 3 }

    public static class EditorGUILayout
    {
        public static Object ObjectField(string label, Object obj, Type objType, bool allowSceneObjects, params GUILayoutOption[] options) => obj;
        public static void LabelField(string label, params GUILayoutOption[] options) { }
        public static bool Toggle(string label, bool value, params GUILayoutOption[] options) => value;
        public static string TextField(string label, string text, params GUILayoutOption[] options) => text;
        public static float FloatField(string label, float value, params GUILayoutOption[] options) => value;
        public static float Slider(string label, float value, float leftValue, float rightValue, params GUILayoutOption[] options) => value;
        public static void HelpBox(string message, MessageType type) { }
        public static Rect BeginHorizontal(params GUILayoutOption[] options) => new Rect();
        public static void EndHorizontal() { }
        public static Vector2 BeginScrollView(Vector2 scrollPosition, params GUILayoutOption[] options) => scrollPosition;
        public static void EndScrollView() { }
    }

    public static class EditorGUI
    {
        public static void BeginDisabledGroup(bool disabled) { }
        public static void EndDisabledGroup() { }
    }

    public static class EditorUtility
    {
        /// <summary>Copies every serialized property of <paramref name="source"/> into
        /// <paramref name="dest"/>, which stays the same object (and the same asset). Unity:
        /// Editor/Mono/EditorUtility.bindings.cs (both branches: <c>CopySerialized([NotNull] Object
        /// source, [NotNull] Object dest)</c>); the two must be of one type. The surface copies
        /// meshes (every array, submesh and blend shape frame, and the name, which Unity serializes
        /// as m_Name).</summary>
        public static void CopySerialized(Object source, Object dest)
        {
            if (source == null || dest == null) throw new ArgumentNullException(source == null ? nameof(source) : nameof(dest));
            if (source.GetType() != dest.GetType()) throw new ArgumentException("CopySerialized: source and destination types do not match");
            dest.CopySerializedFrom(source);
        }

        public static void DisplayProgressBar(string title, string info, float progress) { }
        public static bool DisplayCancelableProgressBar(string title, string info, float progress) => false;
        public static void ClearProgressBar() { }
        public static bool DisplayDialog(string title, string message, string ok, string cancel) => false;
        public static bool DisplayDialog(string title, string message, string ok) => true;
        public static void SetDirty(Object target) { }
        public static string OpenFilePanel(string title, string directory, string extension) => "";
        public static string SaveFilePanel(string title, string directory, string defaultName, string extension) => "";
    }

    public static class EditorApplication
    {
        public delegate void CallbackFunction();
        public static CallbackFunction update;

        // Editor/Mono/EditorApplication.bindings.cs (2021.3 and 6000.0). Unity counts the locks:
        // assemblies reload only once every LockReloadAssemblies has had its UnlockReloadAssemblies.
        // Nothing reloads outside the editor; the count is kept so the pairing could be inspected.
        internal static int reloadLocks;
        public static void LockReloadAssemblies() => reloadLocks++;
        public static void UnlockReloadAssemblies() { if (reloadLocks > 0) reloadLocks--; }
        public static void Exit(int returnValue) => throw new NotSupportedException("EditorApplication.Exit needs the editor");
    }

    public static class AssetDatabase
    {
        static readonly Dictionary<string, Object> Assets = new Dictionary<string, Object>(StringComparer.Ordinal);
        static readonly Dictionary<Object, string> Paths = new Dictionary<Object, string>();

        /// <summary>As Unity documents it (Scripting Reference, AssetDatabase.CreateAsset): "If an
        /// asset already exists at path it will be deleted prior to creating a new asset." The old
        /// object is destroyed, so every reference to it (a renderer's mesh, a prefab's) now reads
        /// as null: what a regeneration that creates the asset again does to a project.</summary>
        public static void CreateAsset(Object asset, string path)
        {
            if (asset == null) throw new ArgumentNullException(nameof(asset));
            if (Assets.TryGetValue(path, out var old) && !ReferenceEquals(old, asset))
            {
                Paths.Remove(old);
                Object.DestroyImmediate(old);
            }
            Assets[path] = asset;
            Paths[asset] = path;
        }
        public static void AddObjectToAsset(Object objectToAdd, string path) { Paths[objectToAdd] = path; }
        public static void SaveAssets() { }
        public static string GetAssetPath(Object assetObject) => assetObject != null && Paths.TryGetValue(assetObject, out var p) ? p : "";
        public static T LoadAssetAtPath<T>(string assetPath) where T : Object =>
            Assets.TryGetValue(assetPath, out var o) ? o as T : null;
        public static string GenerateUniqueAssetPath(string path) => path;
        public static void ImportAsset(string path) { }

        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs (both branches):
        // between the two, imports are queued and run together at StopAssetEditing. Counted as
        // Unity nests them; the surface imports nothing either way.
        internal static int assetEditing;
        public static void StartAssetEditing() => assetEditing++;
        public static void StopAssetEditing() { if (assetEditing > 0) assetEditing--; }
        public static bool IsValidFolder(string path) => path == "Assets" || path.StartsWith("Assets/", StringComparison.Ordinal);
        public static string CreateFolder(string parentFolder, string newFolderName) => "";
        public static bool DeleteAsset(string path)
        {
            if (!Assets.TryGetValue(path, out var o)) return false;
            Assets.Remove(path);
            Paths.Remove(o);
            return true;
        }
        public static T GetBuiltinExtraResource<T>(string path) where T : Object => null;
    }

    /// <summary>Editor/Mono/EditorUtility.cs (both branches).</summary>
    public enum InteractionMode { AutomatedAction, UserAction }

    /// <summary>Editor/Mono/Prefabs/PrefabUtility.cs (both branches). As the Scripting Reference
    /// describes them: SaveAsPrefabAsset makes a Prefab Asset from the object "without modifying
    /// the input objects"; SaveAsPrefabAssetAndConnect also makes "the given GameObject into an
    /// instance of the new Prefab". The surface's asset is a bare GameObject named after the file
    /// (no copy of the components); what it records is whether the scene object is connected.</summary>
    public static class PrefabUtility
    {
        static readonly HashSet<GameObject> Connected = new HashSet<GameObject>();

        public static GameObject SaveAsPrefabAsset(GameObject instanceRoot, string assetPath)
        {
            if (instanceRoot == null) throw new ArgumentNullException(nameof(instanceRoot));
            if (!assetPath.EndsWith(".prefab", StringComparison.Ordinal)) throw new ArgumentException("Given path must end with .prefab", nameof(assetPath));
            var root = new GameObject(System.IO.Path.GetFileNameWithoutExtension(assetPath));
            AssetDatabase.CreateAsset(root, assetPath);
            return root;
        }

        public static GameObject SaveAsPrefabAssetAndConnect(GameObject instanceRoot, string assetPath, InteractionMode action)
        {
            var root = SaveAsPrefabAsset(instanceRoot, assetPath);
            Connected.Add(instanceRoot);
            return root;
        }

        /// <summary>True for a GameObject (or a component of one) that is an instance of a prefab
        /// (Editor/Mono/Prefabs/PrefabUtility.bindings.cs).</summary>
        public static bool IsPartOfPrefabInstance(Object componentOrGameObject)
        {
            if (componentOrGameObject == null) throw new ArgumentNullException(nameof(componentOrGameObject));
            var go = componentOrGameObject as GameObject ?? (componentOrGameObject as Component)?.gameObject;
            return go != null && Connected.Contains(go);
        }
    }

    public static class Undo
    {
        public static void RecordObject(Object objectToUndo, string name) { }
        public static void RegisterCreatedObjectUndo(Object objectToUndo, string name) { }
    }

    public enum DragAndDropVisualMode { None = 0, Copy = 1, Link = 2, Move = 16, Generic = 4, Rejected = 32 }

    public static class DragAndDrop
    {
        public static Object[] objectReferences { get; set; } = new Object[0];
        public static string[] paths { get; set; } = new string[0];
        public static DragAndDropVisualMode visualMode { get; set; }
        public static void AcceptDrag() { }
    }

    public class PreviewRenderUtility
    {
        public PreviewRenderUtility() { }
        public Camera camera => null;
        public Light[] lights => new Light[0];
        public float cameraFieldOfView { get; set; } = 15f;
        public Color ambientColor { get; set; }
        public void BeginPreview(Rect r, GUIStyle previewBackground) => throw new NotSupportedException("previews need the editor");
        public void DrawMesh(Mesh mesh, Matrix4x4 matrix, Material mat, int subMeshIndex) { }
        public void Render(bool allowScriptableRenderPipeline = false, bool updatefov = true) { }
        public void EndAndDrawPreview(Rect r) { }
        public void Cleanup() { }
    }

    public class SceneView : EditorWindow
    {
        public static event Action<SceneView> duringSceneGui;
        public Camera camera => null;
        public static void RepaintAll() { }
    }

    public static class Handles
    {
        public static Color color { get; set; }
        public static void DrawSolidDisc(Vector3 center, Vector3 normal, float radius) { }
        public static void Label(Vector3 position, string text) { }
    }

    public static class HandleUtility
    {
        public static Ray GUIPointToWorldRay(Vector2 position) => new Ray(Vector3.zero, new Vector3(0, 0, 1));
        public static float GetHandleSize(Vector3 position) => 1f;
        public static void AddDefaultControl(int controlId) { }
    }
}
