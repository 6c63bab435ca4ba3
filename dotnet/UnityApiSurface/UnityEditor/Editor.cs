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
        public static int Popup(string label, int selectedIndex, string[] displayedOptions, params GUILayoutOption[] options) => selectedIndex;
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
        /// <summary>Editor/Mono/EditorUtility.bindings.cs (both branches): "Determines if an object
        /// is stored on disk" — assets, and the objects inside a model or prefab asset.</summary>
        public static bool IsPersistent(Object target) => AssetDatabase.IsPersistent(target);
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
        /// <summary>EditorApplication.bindings.cs (both branches); settable here only, for tests of the glue.</summary>
        public static bool isPlayingOrWillChangePlaymode => playing;
        internal static bool playing;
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
            // The folder must be one the AssetDatabase knows (Scripting Reference,
            // AssetDatabase.CreateAsset / CreateFolder; the engine throws "Creating asset at path
            // … failed." from native code otherwise): a folder made on disk behind its back does
            // not count until it is imported.
            string folder = path.Contains("/") ? path.Substring(0, path.LastIndexOf('/')) : "";
            if (!IsValidFolder(folder)) throw new UnityException($"Creating asset at path {path} failed.");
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
        /// <summary>The asset's path; for a component or child of a model or prefab asset, that
        /// asset's path (Scripting Reference, AssetDatabase.GetAssetPath); "" for a scene object.</summary>
        public static string GetAssetPath(Object assetObject)
        {
            if (assetObject == null) return "";
            if (Paths.TryGetValue(assetObject, out var p)) return p;
            var t = (assetObject as GameObject)?.transform ?? (assetObject as Component)?.transform;
            return t != null && Paths.TryGetValue(t.root.gameObject, out p) ? p : "";
        }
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
        static readonly HashSet<string> Folders = new HashSet<string>(StringComparer.Ordinal) { "Assets" };

        /// <summary>Scripting Reference, AssetDatabase.IsValidFolder: "Given a path to a directory in
        /// the Assets folder, relative to the project folder, this method will return true if it
        /// is an existing directory" known to the AssetDatabase: a directory made with
        /// System.IO.Directory.CreateDirectory and not yet imported is not one.</summary>
        public static bool IsValidFolder(string path) => path != null && Folders.Contains(path.TrimEnd('/'));

        /// <summary>Scripting Reference, AssetDatabase.CreateFolder: creates
        /// <paramref name="newFolderName"/> in <paramref name="parentFolder"/> and returns its GUID
        /// (empty on failure); the name is made unique ("Name 1", as GenerateUniqueAssetPath names
        /// it) when a folder or file of that name is already there, on disk too. The surface makes
        /// the directory relative to the working directory (the project root in Unity).</summary>
        public static string CreateFolder(string parentFolder, string newFolderName)
        {
            if (!IsValidFolder(parentFolder)) return "";
            string path = parentFolder + "/" + newFolderName;
            for (int n = 1; Folders.Contains(path) || Assets.ContainsKey(path) || System.IO.Directory.Exists(path) || System.IO.File.Exists(path); n++)
                path = parentFolder + "/" + newFolderName + " " + n;
            System.IO.Directory.CreateDirectory(path);
            Folders.Add(path);
            return Guid.NewGuid().ToString("N");
        }

        /// <summary>Whether <paramref name="obj"/> is an asset or part of one (a component or child
        /// of a model or prefab asset): EditorUtility.IsPersistent's answer.</summary>
        internal static bool IsPersistent(Object obj)
        {
            if (obj == null) return false;
            if (Paths.ContainsKey(obj)) return true;
            var t = (obj as GameObject)?.transform ?? (obj as Component)?.transform;
            return t != null && Paths.ContainsKey(t.root.gameObject);
        }
        public static bool DeleteAsset(string path)
        {
            if (!Assets.TryGetValue(path, out var o)) return false;
            Assets.Remove(path);
            Paths.Remove(o);
            return true;
        }
        static Material s_DefaultMaterial;

        /// <summary>The built-in pipeline's "Default-Material.mat" (a Standard-shader material,
        /// which draws magenta under URP and HDRP); other names are unknown here.</summary>
        public static T GetBuiltinExtraResource<T>(string path) where T : Object
        {
            if (path != "Default-Material.mat" || typeof(T) != typeof(Material)) return null;
            return (T)(Object)(s_DefaultMaterial ??= new Material(Shader.Find("Standard")) { name = "Default-Material" });
        }
    }

    /// <summary>Editor/Mono/EditorUtility.cs (both branches).</summary>
    public enum InteractionMode { AutomatedAction, UserAction }

    /// <summary>Editor/Mono/Prefabs/PrefabUtility.cs (both branches). As the Scripting Reference
    /// describes them: SaveAsPrefabAsset makes a Prefab Asset from the object "without modifying
    /// the input objects"; SaveAsPrefabAssetAndConnect also makes "the given GameObject into an
    /// instance of the new Prefab". The surface's asset is a copy of the hierarchy (every
    /// GameObject and component), named after the file; references inside it point at its own
    /// copies and references to scene objects outside it are lost (null), since an asset cannot
    /// keep them (Manual, "Prefabs": a Prefab Asset cannot reference objects in a scene); it also
    /// records whether the scene object is connected. Saving over an existing prefab replaces
    /// it here (Unity updates it in place, keeping its GUID).</summary>
    public static class PrefabUtility
    {
        static readonly HashSet<GameObject> Connected = new HashSet<GameObject>();

        public static GameObject SaveAsPrefabAsset(GameObject instanceRoot, string assetPath)
        {
            if (instanceRoot == null) throw new ArgumentNullException(nameof(instanceRoot));
            if (!assetPath.EndsWith(".prefab", StringComparison.Ordinal)) throw new ArgumentException("Given path must end with .prefab", nameof(assetPath));
            UnityEditorBridge.IsAsset = AssetDatabase.IsPersistent;
            var root = GameObject.CopyForAsset(instanceRoot);
            root.name = System.IO.Path.GetFileNameWithoutExtension(assetPath);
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

    /// <summary>Editor/Mono/Undo/Undo.bindings.cs (both branches): operations are recorded in
    /// the current group; IncrementCurrentGroup starts a new one, SetCurrentGroupName names it,
    /// CollapseUndoOperations(g) merges every group from g on into g, so one Undo takes back all
    /// of it. The surface keeps the groups and their operations so that tests can count steps.</summary>
    public static class Undo
    {
        internal sealed class Group { public int Index; public string Name = ""; public readonly List<string> Operations = new List<string>(); }
        internal static readonly List<Group> Groups = new List<Group> { new Group() };
        static Group Current => Groups[Groups.Count - 1];

        public static void RecordObject(Object objectToUndo, string name) => Current.Operations.Add(name);
        public static void RegisterCreatedObjectUndo(Object objectToUndo, string name) => Current.Operations.Add(name);
        public static void IncrementCurrentGroup() => Groups.Add(new Group { Index = Current.Index + 1 });
        public static int GetCurrentGroup() => Current.Index;
        public static void SetCurrentGroupName(string name) => Current.Name = name;
        public static string GetCurrentGroupName() => Current.Name;
        public static void CollapseUndoOperations(int groupIndex)
        {
            int first = Groups.FindIndex(g => g.Index == groupIndex);
            if (first < 0) return;
            var into = Groups[first];
            for (int i = Groups.Count - 1; i > first; i--)
            {
                into.Operations.AddRange(Groups[i].Operations);
                Groups.RemoveAt(i);
            }
        }
    }

    public enum DragAndDropVisualMode { None = 0, Copy = 1, Link = 2, Move = 16, Generic = 4, Rejected = 32 }

    public static class DragAndDrop
    {
        public static Object[] objectReferences { get; set; } = new Object[0];
        public static string[] paths { get; set; } = new string[0];
        public static DragAndDropVisualMode visualMode { get; set; }
        public static void AcceptDrag() { }
    }

    /// <summary>Editor/Mono/Inspector/PreviewRenderUtility.cs (both branches): a camera and two
    /// lights. The first light keeps its identity rotation (it shines along +z) and the
    /// scene view's front-light colour; the second is turned to Euler(340, 218, 177).</summary>
    public class PreviewRenderUtility
    {
        readonly Camera _camera;
        readonly Light[] _lights;

        public PreviewRenderUtility()
        {
            _camera = new GameObject("PreRenderCamera").AddComponent<Camera>();
            var l0 = new GameObject("PreRenderLight").AddComponent<Light>();
            l0.color = new Color(0.769f, 0.769f, 0.769f, 1f);
            var l1 = new GameObject("PreRenderLight").AddComponent<Light>();
            l1.transform.rotation = Quaternion.Euler(340, 218, 177);
            l1.color = new Color(.4f * .7f, .4f * .7f, .45f * .7f, 0f);
            _lights = new[] { l0, l1 };
        }

        public Camera camera => _camera;
        public Light[] lights => new[] { _lights[0], _lights[1] };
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
