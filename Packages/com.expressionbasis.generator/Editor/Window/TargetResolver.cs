using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>The target neutral field accepts an OBJ asset, a Mesh, or a scene object whose
    /// SkinnedMeshRenderer or MeshFilter holds one. This says which it is.</summary>
    public static class TargetResolver
    {
        /// <summary>The mesh behind <paramref name="target"/>, or null when it is none of the mesh kinds.</summary>
        public static Mesh MeshOf(Object target)
        {
            switch (target)
            {
                case Mesh m: return m;
                case SkinnedMeshRenderer r: return r.sharedMesh;
                case MeshFilter f: return f.sharedMesh;
                case GameObject g:
                    var smr = g.GetComponent<SkinnedMeshRenderer>();
                    if (smr != null && smr.sharedMesh != null) return smr.sharedMesh;
                    var mf = g.GetComponent<MeshFilter>();
                    return mf != null ? mf.sharedMesh : null;
                default: return null;
            }
        }

        /// <summary>The SkinnedMeshRenderer behind <paramref name="target"/> (the renderer, or a
        /// GameObject with one), or null: the renderer the result can be assigned to.</summary>
        public static SkinnedMeshRenderer SkinnedRendererOf(Object target)
        {
            switch (target)
            {
                case SkinnedMeshRenderer r: return r;
                case GameObject g: return g.GetComponent<SkinnedMeshRenderer>();
                default: return null;
            }
        }

        /// <summary>The renderer Generate may assign its result to: the target's SkinnedMeshRenderer
        /// when it is a scene object. A renderer inside a model or prefab asset (a child of an FBX
        /// in the Project window) is persistent (EditorUtility.IsPersistent): changes to an
        /// imported model are not kept, so "assign" is not offered for it.</summary>
        public static SkinnedMeshRenderer AssignableRendererOf(Object target)
        {
            var r = SkinnedRendererOf(target);
            return r != null && !UnityEditor.EditorUtility.IsPersistent(r) ? r : null;
        }

        /// <summary>The SkinnedMeshRenderers on and below a GameObject <paramref name="target"/>
        /// (a character's root; the face's renderer usually sits on a child), in hierarchy order;
        /// empty for anything else.</summary>
        public static SkinnedMeshRenderer[] RenderersBelow(Object target) =>
            target is GameObject g ? g.GetComponentsInChildren<SkinnedMeshRenderer>(true) : new SkinnedMeshRenderer[0];

        /// <summary>The object Generate uses for <paramref name="target"/>: a GameObject with no
        /// mesh of its own stands for the renderer below it, the <paramref name="index"/>-th of
        /// <see cref="RenderersBelow"/> when there are several (the window lets the user pick);
        /// anything else is itself.</summary>
        public static Object Pick(Object target, int index)
        {
            if (!(target is GameObject g) || g.GetComponent<SkinnedMeshRenderer>() != null || g.GetComponent<MeshFilter>() != null) return target;
            var below = RenderersBelow(g);
            if (below.Length == 0) return target;
            return below[index >= 0 && index < below.Length ? index : 0];
        }

        /// <summary>The materials of the renderer behind <paramref name="target"/>, or null.</summary>
        public static Material[] MaterialsOf(Object target)
        {
            switch (target)
            {
                case Renderer r: return r.sharedMaterials;
                case MeshFilter f: return MaterialsOf(f.gameObject);
                case GameObject g:
                    Renderer smr = g.GetComponent<SkinnedMeshRenderer>();
                    var renderer = smr != null ? smr : g.GetComponent<MeshRenderer>();
                    return renderer != null ? renderer.sharedMaterials : null;
                default: return null;
            }
        }
    }
}
