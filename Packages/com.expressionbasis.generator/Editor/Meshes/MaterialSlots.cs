using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// A renderer draws submesh i with material i (Renderer.sharedMaterials); with a single
    /// sharedMaterial only the first submesh renders. An OBJ becomes one submesh per `usemtl`
    /// (the ICT head has 11), so renderers get one slot per submesh.
    /// </summary>
    public static class MaterialSlots
    {
        /// <summary><paramref name="subMeshCount"/> materials: <paramref name="existing"/>[i] where
        /// it has a non-null one, else <paramref name="fallback"/>.</summary>
        public static Material[] For(int subMeshCount, Material[] existing, Material fallback)
        {
            var m = new Material[System.Math.Max(1, subMeshCount)];
            for (int i = 0; i < m.Length; i++)
                m[i] = existing != null && i < existing.Length && existing[i] != null ? existing[i] : fallback;
            return m;
        }
    }
}
