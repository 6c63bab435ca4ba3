using System;
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>Surface of GameObject: holds components; AddComponent sends Awake and OnEnable
    /// to behaviours as the engine does.</summary>
    public sealed class GameObject : Object
    {
        readonly List<Component> _components = new List<Component>();

        public GameObject(string name)
        {
            this.name = name;
            AddComponent<Transform>();
        }

        public GameObject gameObject => this;
        public Transform transform => GetComponent<Transform>();

        public T AddComponent<T>() where T : Component
        {
            var c = (T)Activator.CreateInstance(typeof(T), true);
            c.owner = this;
            c.name = name;
            _components.Add(c);
            MessageInvoker.Send(c, "Awake");
            MessageInvoker.Send(c, "OnEnable");
            return c;
        }

        public T GetComponent<T>()
        {
            foreach (var c in _components)
                if (c is T t) return t;
            return default;
        }

        /// <summary>This object's components of type T, then its children's, depth first, as
        /// Runtime/Export/Scripting/GameObject.bindings.cs (GetComponentsInChildren, both branches).</summary>
        public T[] GetComponentsInChildren<T>(bool includeInactive)
        {
            var found = new List<T>();
            Collect(transform, found);
            return found.ToArray();
        }

        public T[] GetComponentsInChildren<T>() => GetComponentsInChildren<T>(false);

        static void Collect<T>(Transform t, List<T> found)
        {
            foreach (var c in t.gameObject._components) if (c is T x) found.Add(x);
            for (int i = 0; i < t.childCount; i++) Collect(t.GetChild(i), found);
        }
    }

    public class Component : Object
    {
        internal GameObject owner;
        public GameObject gameObject => owner;
        public Transform transform => owner?.GetComponent<Transform>();
        public T GetComponent<T>() => owner == null ? default : owner.GetComponent<T>();
        public T[] GetComponentsInChildren<T>(bool includeInactive) => owner.GetComponentsInChildren<T>(includeInactive);
        public T[] GetComponentsInChildren<T>() => owner.GetComponentsInChildren<T>(false);
    }

    public class Transform : Component
    {
        protected Transform() { }

        public Vector3 position { get; set; }
        public Quaternion rotation { get; set; } = Quaternion.identity;
        public Vector3 forward => rotation * Vector3.forward;

        // The hierarchy (Runtime/Transform/ScriptBindings/Transform.bindings.cs, both branches):
        // parent, SetParent, childCount, GetChild.
        Transform _parent;
        readonly List<Transform> _children = new List<Transform>();

        public Transform parent { get => _parent; set => SetParent(value); }

        public void SetParent(Transform p)
        {
            _parent?._children.Remove(this);
            _parent = p;
            p?._children.Add(this);
        }

        public int childCount => _children.Count;

        public Transform GetChild(int index) => _children[index];

        public Transform root => _parent == null ? this : _parent.root;
    }

    public class Behaviour : Component { }

    public class MonoBehaviour : Behaviour { }

    public class Renderer : Component
    {
        Material[] _materials = new Material[0];

        /// <summary>The first of <see cref="sharedMaterials"/> (the engine's sharedMaterial).</summary>
        public Material sharedMaterial
        {
            get => _materials.Length > 0 ? _materials[0] : null;
            set => _materials = new[] { value };
        }

        /// <summary>One material per submesh (Renderer.sharedMaterials; the getter returns a copy, as the engine does).</summary>
        public Material[] sharedMaterials
        {
            get => (Material[])_materials.Clone();
            set => _materials = value == null ? new Material[0] : (Material[])value.Clone();
        }
    }

    /// <summary>Stores weights per blend shape index; out-of-range indices are ignored, as the engine does (with a log).</summary>
    public class SkinnedMeshRenderer : Renderer
    {
        readonly Dictionary<int, float> _weights = new Dictionary<int, float>();
        Transform[] _bones = new Transform[0];

        /// <summary>The bones that skin the mesh, one per bind pose
        /// (Runtime/Export/Graphics/GraphicsRenderers.bindings.cs, both branches: <c>extern public
        /// Transform[] bones { get; set; }</c>, copied in and out as every array property of the
        /// engine). A new renderer has none: Unity skins a mesh with bind poses and bone weights
        /// only when <c>bones.Length == sharedMesh.bindposes.Length</c>, else it logs "Bones do not
        /// match bindpose" and draws it wrongly.</summary>
        public Transform[] bones
        {
            get => (Transform[])_bones.Clone();
            set => _bones = value == null ? new Transform[0] : (Transform[])value.Clone();
        }

        /// <summary>GraphicsRenderers.bindings.cs: <c>extern public Transform rootBone { get; set; }</c>; null on a new renderer.</summary>
        public Transform rootBone { get; set; }

        public Mesh sharedMesh { get; set; }

        public float GetBlendShapeWeight(int index) => _weights.TryGetValue(index, out var w) ? w : 0f;

        public void SetBlendShapeWeight(int index, float value)
        {
            if (sharedMesh == null || index < 0 || index >= sharedMesh.blendShapeCount) return;
            _weights[index] = value;
        }

        public void BakeMesh(Mesh mesh) => throw new NotSupportedException("BakeMesh needs the engine");
    }

    public sealed class MeshFilter : Component
    {
        public Mesh sharedMesh { get; set; }
    }

    public class MeshRenderer : Renderer { }

    public sealed class Camera : Behaviour
    {
        public float nearClipPlane { get; set; } = 0.3f;
        public float farClipPlane { get; set; } = 1000f;
    }

    public sealed class Light : Behaviour
    {
        public Color color { get; set; }
    }

    /// <summary>Unity's three public constructors, so that overload resolution here is Unity's
    /// (a bare <c>new Material(null)</c> is ambiguous there, and must be here too). Unity throws
    /// on a null shader.</summary>
    public class Material : Object
    {
        public Material(Shader shader)
        {
            if (shader == null) throw new ArgumentNullException(nameof(shader));
            this.shader = shader;
        }

        public Material(Material source) { shader = source?.shader; }

        [Obsolete("Creating materials from shader source string will be removed in the future. Use Shader assets instead.", false)]
        public Material(string contents) { }

        internal Shader shader;
    }

    public sealed class Shader : Object
    {
        Shader() { }

        /// <summary>The surface knows every shader name (the engine would look it up).</summary>
        public static Shader Find(string name) => new Shader { name = name };
    }

    /// <summary>Runtime/Export/Scripting/UnityEngineObject... UnityException (both branches).</summary>
    public class UnityException : Exception
    {
        public UnityException(string message) : base(message) { }
    }

    public static class Debug
    {
        public static void Log(object message) => Console.WriteLine(message);
        public static void LogWarning(object message) => Console.Error.WriteLine(message);
        public static void LogError(object message) => Console.Error.WriteLine(message);
    }
}
