using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>What the background transfer hands back to the main thread to turn into assets.</summary>
    public sealed class TransferOutcome
    {
        /// <summary>The target's Unity vertices (split at seams) and their map to positions.</summary>
        public UnityMeshLayout TargetLayout;
        public Vec3[] TargetPositions;
        public int[] TargetTriangles;
        public UnityMeshLayout SourceLayout;
        public Vec3[] SourcePositions;
        public int[] SourceTriangles;
        public Vec3[][] SourceShapes;
        public TransferResult Result;
        /// <summary>The marker-based correspondence, when the meshes differ in topology; else null.</summary>
        public MeshCorrespondence Correspondence;
        /// <summary>True when <see cref="Correspondence"/> came from the cache rather than being computed
        /// (a reused one has no rounds: <see cref="MapFile.Read"/> does not load them).</summary>
        public bool CorrespondenceReused;
        /// <summary>The cache file of the correspondence (written or read), or null without a cache.</summary>
        public string CorrespondenceCacheFile;
        /// <summary>One line for the window: whether the correspondence was computed or reused; null
        /// for meshes of the same topology.</summary>
        public string CorrespondenceNote;
    }
}
