using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Which pieces of one mesh may correspond to which pieces of the other, from the markers: a
    /// source piece (an eyeball, a tooth, the face) matches the target pieces its markers land on,
    /// and a target piece the source pieces whose markers land on it. Closest points and triangle
    /// matches are looked for only there, so an eyeball's triangles never pair with the eyelid's
    /// just because the eyelid is nearer. A piece without markers matches nothing: a source piece
    /// without one is left out of the transfer, and a target piece without one (the target's own
    /// teeth, lashes, hair cards) has no counterpart, so it gets no partners in M.
    /// </summary>
    public sealed class PieceMatching
    {
        public int[] SourceTrianglePiece { get; }
        public int[] TargetTrianglePiece { get; }
        /// <summary>For each source piece, the target pieces it may match (none for a piece
        /// without markers).</summary>
        public bool[][] TargetPiecesOfSource { get; }
        /// <summary>For each target piece, the source pieces it may match.</summary>
        public bool[][] SourcePiecesOfTarget { get; }
        public int[] SourceVertexPiece { get; }
        public int[] TargetVertexPiece { get; }

        public PieceMatching(int sourceVertices, int[] sourceTriangles, int targetVertices, int[] targetTriangles, MarkerSet markers)
        {
            SourceVertexPiece = MeshAdjacency.Pieces(sourceVertices, sourceTriangles, null, out int sourcePieces);
            TargetVertexPiece = MeshAdjacency.Pieces(targetVertices, targetTriangles, null, out int targetPieces);
            SourceTrianglePiece = TrianglePieces(sourceTriangles, SourceVertexPiece);
            TargetTrianglePiece = TrianglePieces(targetTriangles, TargetVertexPiece);
            TargetPiecesOfSource = new bool[sourcePieces][];
            SourcePiecesOfTarget = new bool[targetPieces][];
            for (int i = 0; i < sourcePieces; i++) TargetPiecesOfSource[i] = new bool[targetPieces];
            for (int i = 0; i < targetPieces; i++) SourcePiecesOfTarget[i] = new bool[sourcePieces];
            foreach (var m in markers.Pairs)
            {
                int s = SourceVertexPiece[m.Source], t = TargetVertexPiece[m.Target];
                if (s < 0 || t < 0) continue;
                TargetPiecesOfSource[s][t] = true;
                SourcePiecesOfTarget[t][s] = true;
            }
        }

        /// <summary>Whether a marker touches target piece <paramref name="piece"/> (else it matches nothing).</summary>
        public bool IsMarkedTarget(int piece) => piece >= 0 && System.Array.IndexOf(SourcePiecesOfTarget[piece], true) >= 0;

        static int[] TrianglePieces(int[] triangles, int[] vertexPiece)
        {
            var p = new int[triangles.Length / 3];
            for (int t = 0; t < p.Length; t++) p[t] = vertexPiece[triangles[3 * t]];
            return p;
        }

        /// <summary>Allowed target pieces for a source vertex (null, all, when it is in no piece).</summary>
        public bool[] TargetsForSourceVertex(int v) => SourceVertexPiece[v] >= 0 ? TargetPiecesOfSource[SourceVertexPiece[v]] : null;
        public bool[] SourcesForTargetVertex(int v) => TargetVertexPiece[v] >= 0 ? SourcePiecesOfTarget[TargetVertexPiece[v]] : null;
    }
}
