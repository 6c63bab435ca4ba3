using System;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Pipeline
{
    /// <summary>Keeps correspondences between runs (the Unity project's Library folder). The job
    /// hands it everything the correspondence depends on and a way to compute it.</summary>
    public interface ICorrespondenceCache
    {
        /// <summary>The kept correspondence for these inputs, or <paramref name="compute"/>()'s
        /// (then kept). <paramref name="note"/> says which, in one sentence for the user.</summary>
        MeshCorrespondence GetOrCompute(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                        MarkerSet markers, CorrespondenceOptions options,
                                        Func<MeshCorrespondence> compute, out CorrespondenceCacheUse use);
    }

    /// <summary>What the cache did for one run.</summary>
    public struct CorrespondenceCacheUse
    {
        public bool Reused;
        /// <summary>The cache file read or written.</summary>
        public string File;
        /// <summary>Why the computed correspondence could not be kept; null when it was.</summary>
        public string StoreFailure;
    }
}
