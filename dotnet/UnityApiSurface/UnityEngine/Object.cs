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

        public override string ToString() => name ?? GetType().Name;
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
