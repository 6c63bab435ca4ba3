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
