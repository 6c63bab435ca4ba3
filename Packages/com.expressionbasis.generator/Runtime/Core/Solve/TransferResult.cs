using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    public sealed class ShapeStatistics
    {
        /// <summary>Largest and mean distance of the output's vertices from the target neutral.</summary>
        public double MaxDisplacement { get; set; }
        public double MeanDisplacement { get; set; }
        /// <summary>sqrt(Σ w‖T_t − S_s P_t‖² / Σ w‖S_s P_t − P_t‖²) over M, w the pairs' weights
        /// (<see cref="PairWeights"/>): how much of the source's in-plane gradient change the output
        /// fails to reproduce (0 = all of it).</summary>
        public double GradientResidual { get; set; }
    }

    public sealed class TransferResult
    {
        public Vec3[][] Shapes { get; set; }
        public ShapeStatistics[] Statistics { get; set; }
        public SimilarityTransform Alignment { get; set; }
        public int FreeVertexCount { get; set; }
        public int PinnedCount { get; set; }
        public int AnchorCount { get; set; }
        public int IsolatedCount { get; set; }
        public int ComponentCount { get; set; }
        /// <summary>Target vertices beyond M's reach, held at the neutral (<see cref="TargetCoverage"/>).</summary>
        public int UncoveredCount { get; set; }
        /// <summary>Target vertices in pieces without a counterpart, and those pieces.</summary>
        public int UnmatchedCount { get; set; }
        public int UnmatchedPieceCount { get; set; }
        /// <summary>Unmatched pieces moved rigidly (<see cref="UnmatchedPieceMotion.Follow"/>); the others stay.</summary>
        public int FollowingPieceCount { get; set; }
        /// <summary>Target triangles with an identity term (the border rings and the first ring beyond).</summary>
        public int IdentityTriangleCount { get; set; }
        public int DegenerateTargetTriangles { get; set; }
        public int DegenerateSourceTriangles { get; set; }
        public int FactorNonZeros { get; set; }
        /// <summary>The system of the solve, with <see cref="TransferOptions.KeepLinearSystem"/>; else null.</summary>
        public LinearSystem LinearSystem { get; set; }
        /// <summary>What closure did (Closure.cs); null when it was off.</summary>
        public ClosureReport Closure { get; set; }
        /// <summary>What the caller should tell the user about the inputs (one sentence each, naming
        /// the shape), for example a source shape that moves nearly every vertex and so leaves
        /// pinning almost nothing to hold. Empty when there is nothing to say.</summary>
        public List<string> Warnings { get; } = new List<string>();
        /// <summary>Seconds per phase, in the order they ran.</summary>
        public List<KeyValuePair<string, double>> Timings { get; } = new List<KeyValuePair<string, double>>();
        /// <summary>Bytes allocated in each phase, where <see cref="TransferOptions.AllocatedBytes"/> is set.</summary>
        public List<KeyValuePair<string, long>> Allocations { get; } = new List<KeyValuePair<string, long>>();
    }

    /// <summary>(Gᵀ G)_ff (upper triangle) and its right-hand sides, as the solve got them.</summary>
    public sealed class LinearSystem
    {
        public CSparse.Storage.CompressedColumnStorage<double> Matrix { get; set; }
        public double[][] RightHandSides { get; set; }
    }
}
