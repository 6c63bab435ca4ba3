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
    }

    public class Component : Object
    {
        internal GameObject owner;
        public GameObject gameObject => owner;
        public Transform transform => owner?.GetComponent<Transform>();
        public T GetComponent<T>() => owner == null ? default : owner.GetComponent<T>();
    }

    public class Transform : Component
    {
        protected Transform() { }

        public Vector3 position { get; set; }
        public Quaternion rotation { get; set; } = Quaternion.identity;
        public Vector3 forward => rotation * Vector3.forward;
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

    public sealed class Light : Behaviour { }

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

    public static class Debug
    {
        public static void Log(object message) => Console.WriteLine(message);
        public static void LogWarning(object message) => Console.Error.WriteLine(message);
        public static void LogError(object message) => Console.Error.WriteLine(message);
    }
}
