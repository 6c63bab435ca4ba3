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
    }
}
