using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>What the background transfer hands back to the main thread to turn into assets:
    /// the core job's result plus the Unity vertex layouts of both meshes.</summary>
    public sealed class TransferOutcome
    {
        /// <summary>The core job's whole result (timings, warnings, written files).</summary>
        public GenerateResult Job;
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

        /// <summary>The outcome of a finished job; <paramref name="unityTarget"/> is the welded Unity
        /// mesh when the target was one (its layout is kept), else the OBJ's layout is built.</summary>
        public static TransferOutcome From(GenerateResult r, WeldedMesh unityTarget)
        {
            return new TransferOutcome
            {
                Job = r,
                SourceLayout = ObjToUnityLayout.Build(r.SourceNeutral),
                SourcePositions = r.SourceNeutral.Positions,
                SourceTriangles = r.SourceNeutral.Triangles,
                SourceShapes = r.SourceShapes,
                TargetLayout = unityTarget != null ? unityTarget.Layout : ObjToUnityLayout.Build(r.Target),
                TargetPositions = r.TargetPositions,
                TargetTriangles = r.TargetTriangles,
                Result = r.Transfer,
                Correspondence = r.Correspondence,
                CorrespondenceReused = r.CacheUse?.Reused ?? false,
                CorrespondenceCacheFile = r.CacheUse?.File,
                CorrespondenceNote = r.CorrespondenceNote,
            };
        }
    }
}
