using System;

namespace UnityEngine
{
    /// <summary>Surface of UnityEngine.Quaternion: only what the glue uses to place the preview
    /// camera (Euler angles in degrees, Z then X then Y as Unity applies them).</summary>
    public struct Quaternion
    {
        public float x, y, z, w;

        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }

        public static Quaternion identity => new Quaternion(0, 0, 0, 1);

        public static Quaternion Euler(float x, float y, float z)
        {
            double d = Math.PI / 360.0;
            double cx = Math.Cos(x * d), sx = Math.Sin(x * d);
            double cy = Math.Cos(y * d), sy = Math.Sin(y * d);
            double cz = Math.Cos(z * d), sz = Math.Sin(z * d);
            return new Quaternion(
                (float)(cy * sx * cz + sy * cx * sz),
                (float)(sy * cx * cz - cy * sx * sz),
                (float)(cy * cx * sz - sy * sx * cz),
                (float)(cy * cx * cz + sy * sx * sz));
        }

        public static Vector3 operator *(Quaternion rotation, Vector3 point)
        {
            var u = new Vector3(rotation.x, rotation.y, rotation.z);
            var t = 2f * Vector3.Cross(u, point);
            return point + rotation.w * t + Vector3.Cross(u, t);
        }
    }

    /// <summary>Surface of UnityEngine.Matrix4x4: opaque here; the preview passes it to the renderer.</summary>
    /// <summary>Opaque here: the glue only passes matrices to the preview, so no element is stored.</summary>
    public struct Matrix4x4
    {
        public static Matrix4x4 identity => new Matrix4x4();
        public static Matrix4x4 TRS(Vector3 pos, Quaternion q, Vector3 s) => new Matrix4x4();
    }

    public struct Ray
    {
        Vector3 _origin, _direction;
        public Ray(Vector3 origin, Vector3 direction) { _origin = origin; _direction = direction.normalized; }
        public Vector3 origin { get => _origin; set => _origin = value; }
        // As Unity: the setter normalises.
        public Vector3 direction { get => _direction; set => _direction = value.normalized; }
    }

    public struct Rect
    {
        public Rect(float x, float y, float width, float height) { this.x = x; this.y = y; this.width = width; this.height = height; }
        public float x { get; set; }
        public float y { get; set; }
        public float width { get; set; }
        public float height { get; set; }
        public bool Contains(Vector2 point) => point.x >= x && point.x < x + width && point.y >= y && point.y < y + height;
    }

    public struct Color
    {
        public float r, g, b, a;
        public Color(float r, float g, float b) { this.r = r; this.g = g; this.b = b; a = 1; }
        public Color(float r, float g, float b, float a) { this.r = r; this.g = g; this.b = b; this.a = a; }
        public static Color yellow => new Color(1f, 235f / 255f, 4f / 255f);
        public static Color cyan => new Color(0f, 1f, 1f);
    }
}

namespace UnityEngine
{
    /// <summary>Runtime/Export/Math/Vector4.cs (both branches): the four components, as mesh tangents use them.</summary>
    public struct Vector4
    {
        public float x, y, z, w;
        public Vector4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
    }

    /// <summary>Runtime/Export/Graphics/Mesh.cs (both branches): up to four bone influences per
    /// vertex (the legacy <c>Mesh.boneWeights</c> form).</summary>
    public struct BoneWeight
    {
        public float weight0 { get; set; }
        public float weight1 { get; set; }
        public float weight2 { get; set; }
        public float weight3 { get; set; }
        public int boneIndex0 { get; set; }
        public int boneIndex1 { get; set; }
        public int boneIndex2 { get; set; }
        public int boneIndex3 { get; set; }
    }

    /// <summary>Runtime/Export/Graphics/Mesh.cs (both branches): one bone influence; a vertex may
    /// have any number (<c>Mesh.SetBoneWeights(NativeArray&lt;byte&gt;, NativeArray&lt;BoneWeight1&gt;)</c>).</summary>
    public struct BoneWeight1 : IEquatable<BoneWeight1>
    {
        public float weight { get; set; }
        public int boneIndex { get; set; }
        public bool Equals(BoneWeight1 other) => weight.Equals(other.weight) && boneIndex == other.boneIndex;
        public override bool Equals(object obj) => obj is BoneWeight1 b && Equals(b);
        public override int GetHashCode() => HashCode.Combine(weight, boneIndex);
    }
}

namespace Unity.Collections
{
    /// <summary>Runtime/Export/NativeArray/NativeArray.cs (both branches): Allocator's values.</summary>
    public enum Allocator { Invalid = 0, None = 1, Temp = 2, TempJob = 3, Persistent = 4, AudioKernel = 5 }

    /// <summary>The part of Unity.Collections.NativeArray&lt;T&gt; (Runtime/Export/NativeArray/NativeArray.cs,
    /// both branches) the tests use: made from a managed array, indexed, copied out, disposed.
    /// Managed memory here; the engine's is native.</summary>
    public struct NativeArray<T> : System.IDisposable where T : struct
    {
        T[] _data;
        public NativeArray(T[] array, Allocator allocator) { _data = (T[])array.Clone(); }
        internal static NativeArray<T> Wrap(T[] data) => new NativeArray<T> { _data = data };
        public int Length => _data?.Length ?? 0;
        public bool IsCreated => _data != null;
        public T this[int index] { get => _data[index]; set => _data[index] = value; }
        public T[] ToArray() => _data == null ? new T[0] : (T[])_data.Clone();
        public void Dispose() { _data = null; }
    }
}
