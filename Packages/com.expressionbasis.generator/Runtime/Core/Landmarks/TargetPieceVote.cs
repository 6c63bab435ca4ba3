using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// The target piece each template piece's landmarks belong on: the one most of that piece's
    /// provisional targets (after the pose) land on. The skin's landmarks then stay on the target's
    /// skin even where its eyeballs, lashes or teeth lie closer to a fitted landmark.
    /// </summary>
    public sealed class TargetPieceVote
    {
        readonly int[] _sourceVertexPiece;
        readonly Dictionary<int, bool[]> _allowed = new Dictionary<int, bool[]>();
        public int[] TargetTrianglePiece { get; }

        public TargetPieceVote(int sourceVertices, int[] sourceTriangles, int targetVertices, int[] targetTriangles, MarkerSet provisional)
        {
            _sourceVertexPiece = MeshAdjacency.Pieces(sourceVertices, sourceTriangles, null, out _);
            var targetVertexPiece = MeshAdjacency.Pieces(targetVertices, targetTriangles, null, out int targetPieces);
            TargetTrianglePiece = new int[targetTriangles.Length / 3];
            for (int t = 0; t < TargetTrianglePiece.Length; t++) TargetTrianglePiece[t] = targetVertexPiece[targetTriangles[3 * t]];
            var votes = new Dictionary<int, Dictionary<int, int>>();
            foreach (var p in provisional.Pairs)
            {
                int s = _sourceVertexPiece[p.Source], t = targetVertexPiece[p.Target];
                if (s < 0 || t < 0) continue;
                if (!votes.TryGetValue(s, out var count)) votes[s] = count = new Dictionary<int, int>();
                count.TryGetValue(t, out int n);
                count[t] = n + 1;
            }
            foreach (var kv in votes)
            {
                int best = -1, most = 0;
                foreach (var c in kv.Value) if (c.Value > most) { most = c.Value; best = c.Key; }
                var allowed = new bool[targetPieces];
                allowed[best] = true;
                _allowed[kv.Key] = allowed;
            }
        }

        /// <summary>The target pieces allowed for a landmark on source vertex <paramref name="v"/> (null: any).</summary>
        public bool[] AllowedFor(int v) => _sourceVertexPiece[v] >= 0 && _allowed.TryGetValue(_sourceVertexPiece[v], out var a) ? a : null;
    }
}
