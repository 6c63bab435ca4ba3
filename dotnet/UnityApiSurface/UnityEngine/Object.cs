using System;

namespace UnityEngine
{
    /// <summary>Surface of UnityEngine.Object: a name and hide flags; destroying only marks it,
    /// so tests can see what the glue released.</summary>
    public class Object
    {
        public string name { get; set; }
        public HideFlags hideFlags { get; set; }

        internal bool destroyed;

        public static void DestroyImmediate(Object obj)
        {
            if (obj != null) obj.destroyed = true;
        }

        /// <summary>A copy of <paramref name="original"/>, named "(Clone)" as the engine names it.
        /// Meshes copy every array, submesh and blend shape frame.</summary>
        public static T Instantiate<T>(T original) where T : Object
        {
            if (original == null) throw new ArgumentException("The Object you want to instantiate is null.");
            var copy = (T)original.CloneForInstantiate();
            copy.name = original.name + "(Clone)";
            copy.destroyed = false;
            return copy;
        }

        internal virtual Object CloneForInstantiate() => (Object)MemberwiseClone();

        /// <summary>EditorUtility.CopySerialized's copy into this object (same type); the surface
        /// knows how to copy meshes only.</summary>
        internal virtual void CopySerializedFrom(Object source) =>
            throw new NotSupportedException("the API surface copies serialized data of meshes only");

        public override string ToString() => name ?? GetType().Name;

        // Unity's "fake null": a destroyed object compares equal to null and converts to false.
        public static bool operator ==(Object x, Object y) => CompareBaseObjects(x, y);
        public static bool operator !=(Object x, Object y) => !CompareBaseObjects(x, y);
        public static implicit operator bool(Object exists) => !CompareBaseObjects(exists, null);

        public override bool Equals(object other)
        {
            var o = other as Object;
            if (o == null && other != null && !(other is Object)) return false;
            return CompareBaseObjects(this, o);
        }

        public override int GetHashCode() => base.GetHashCode();

        static bool CompareBaseObjects(Object a, Object b)
        {
            bool aNull = ReferenceEquals(a, null) || a.destroyed;
            bool bNull = ReferenceEquals(b, null) || b.destroyed;
            if (aNull || bNull) return aNull && bNull;
            return ReferenceEquals(a, b);
        }
    }

    [Flags]
    public enum HideFlags
    {
        None = 0,
        HideInHierarchy = 1,
        HideInInspector = 2,
        DontSaveInEditor = 4,
        NotEditable = 8,
        DontSaveInBuild = 16,
        DontUnloadUnusedAsset = 32,
        DontSave = 52,
        HideAndDontSave = 61,
    }
}
