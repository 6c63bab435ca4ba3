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

        // Object.Instantiate of a GameObject (Scripting Reference, Object.Instantiate: "clones the
        // object original and returns the clone ... all child objects and components will also be
        // cloned"; references to objects inside the cloned hierarchy are remapped to their
        // clones, references outside it are kept). Behaviours get Awake and OnEnable.
        internal override Object CloneForInstantiate()
        {
            var map = new Dictionary<Object, Object>();
            var copy = CopyHierarchy(this, null, map);
            foreach (var o in map.Values) if (o is Component c) c.RemapReferences(map, keepOutside: true);
            foreach (var o in map.Values) if (o is Behaviour) { MessageInvoker.Send(o, "Awake"); MessageInvoker.Send(o, "OnEnable"); }
            return copy;
        }

        /// <summary>A copy of <paramref name="root"/>'s hierarchy for a prefab asset: references to
        /// objects outside it become null, as an asset cannot keep scene references (PrefabUtility).</summary>
        internal static GameObject CopyForAsset(GameObject root)
        {
            var map = new Dictionary<Object, Object>();
            var copy = CopyHierarchy(root, null, map);
            foreach (var o in map.Values) if (o is Component c) c.RemapReferences(map, keepOutside: false);
            return copy;
        }

        static GameObject CopyHierarchy(GameObject g, Transform parent, Dictionary<Object, Object> map)
        {
            var copy = new GameObject(g.name);
            map[g] = copy;
            map[g.transform] = copy.transform;
            copy.transform.position = g.transform.position;
            copy.transform.rotation = g.transform.rotation;
            copy.transform.SetParent(parent);
            foreach (var c in g._components)
            {
                if (c is Transform) continue;
                var cc = c.CopyComponent();
                cc.owner = copy;
                copy._components.Add(cc);
                map[c] = cc;
            }
            for (int i = 0; i < g.transform.childCount; i++) CopyHierarchy(g.transform.GetChild(i).gameObject, copy.transform, map);
            return copy;
        }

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

        /// <summary>A copy of this component's serialized state, as Unity copies it: lists and
        /// arrays and the plain serializable objects in them are copied; references to Unity
        /// objects are kept (then remapped by <see cref="RemapReferences"/>).</summary>
        internal virtual Component CopyComponent()
        {
            var c = (Component)MemberwiseClone();
            for (var t = GetType(); t != null && t != typeof(Component); t = t.BaseType)
                foreach (var f in t.GetFields(System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.Public |
                                              System.Reflection.BindingFlags.NonPublic | System.Reflection.BindingFlags.DeclaredOnly))
                    f.SetValue(c, DeepCopy(f.GetValue(this)));
            return c;
        }

        static object DeepCopy(object v)
        {
            if (v == null || v is Object || v is string || v.GetType().IsPrimitive || v.GetType().IsEnum) return v;
            if (v is Array a)
            {
                var r = Array.CreateInstance(a.GetType().GetElementType(), a.Length);
                for (int i = 0; i < a.Length; i++) r.SetValue(DeepCopy(a.GetValue(i)), i);
                return r;
            }
            if (v is System.Collections.IList list && v.GetType().IsGenericType)
            {
                var r = (System.Collections.IList)Activator.CreateInstance(v.GetType());
                foreach (var e in list) r.Add(DeepCopy(e));
                return r;
            }
            if (v is System.Collections.IDictionary d)
            {
                var r = (System.Collections.IDictionary)Activator.CreateInstance(v.GetType());
                foreach (System.Collections.DictionaryEntry e in d) r.Add(e.Key, DeepCopy(e.Value));
                return r;
            }
            if (v.GetType().IsClass && v.GetType().IsDefined(typeof(SerializableAttribute), false))
            {
                var m = typeof(object).GetMethod("MemberwiseClone", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic);
                return m.Invoke(v, null);
            }
            return v;
        }

        /// <summary>Points references to objects of the copied hierarchy at their copies; others
        /// are kept (<paramref name="keepOutside"/>) or cleared (a prefab asset).</summary>
        internal virtual void RemapReferences(Dictionary<Object, Object> map, bool keepOutside) { }

        internal static T Remap<T>(T o, Dictionary<Object, Object> map, bool keepOutside) where T : Object
        {
            if (o == null) return null;
            if (map.TryGetValue(o, out var c)) return (T)c;
            return keepOutside || UnityEditorBridge.IsAsset(o) ? o : null;
        }
    }

    /// <summary>Lets the engine side ask the editor side whether an object is an asset (which a
    /// prefab asset may reference), without UnityEngine depending on UnityEditor.</summary>
    internal static class UnityEditorBridge
    {
        public static Func<Object, bool> IsAsset = _ => false;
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

        internal override void RemapReferences(Dictionary<Object, Object> map, bool keepOutside)
        {
            for (int i = 0; i < _bones.Length; i++) _bones[i] = Remap(_bones[i], map, keepOutside);
            rootBone = Remap(rootBone, map, keepOutside);
            sharedMesh = Remap(sharedMesh, map, keepOutside);
        }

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

        internal override void RemapReferences(Dictionary<Object, Object> map, bool keepOutside) =>
            sharedMesh = Remap(sharedMesh, map, keepOutside);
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
