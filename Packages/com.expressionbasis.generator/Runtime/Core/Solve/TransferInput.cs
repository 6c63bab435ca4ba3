using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>Everything the solve needs, already read: positions and triangles only.</summary>
    public sealed class TransferInput
    {
        public Vec3[] SourceNeutral { get; set; }
        public int[] SourceTriangles { get; set; }
        public IReadOnlyList<Vec3[]> SourceShapes { get; set; }
        /// <summary>Optional names of <see cref="SourceShapes"/>, in the same order, for messages
        /// (<see cref="TransferResult.Warnings"/>); null names them by index.</summary>
        public IReadOnlyList<string> ShapeNames { get; set; }
        public Vec3[] TargetNeutral { get; set; }
        public int[] TargetTriangles { get; set; }

        /// <summary>M; null means the identity (same topology).</summary>
        public TriangleMap Map { get; set; }
        /// <summary>Where each target vertex sits on the source; null means vertex i ↔ vertex i.</summary>
        public VertexCorrespondence Vertices { get; set; }
        /// <summary>The source neutral deformed onto the target (in the target's frame), from the
        /// correspondence; null for the same topology, where it is the target itself.</summary>
        public Vec3[] DeformedSource { get; set; }
        /// <summary>Source-to-target alignment; null means fit it over corresponding vertices
        /// (or use the identity when <see cref="TransferOptions.Align"/> is off).</summary>
        public SimilarityTransform Alignment { get; set; }

        /// <summary>Transfer across topologies through a computed or loaded correspondence: sets
        /// M, the vertex correspondence, the alignment and the fitted source.</summary>
        public TransferInput Through(MeshCorrespondence correspondence)
        {
            if (correspondence == null) return this;
            Map = correspondence.Map;
            Vertices = correspondence.Vertices;
            Alignment = correspondence.Alignment;
            DeformedSource = correspondence.DeformedSource;
            return this;
        }
    }
}
