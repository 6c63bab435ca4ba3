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
