using System;
using System.Collections.Generic;
using System.IO;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// Writes many meshes over one template (a run's expressions over the target) as OBJ bytes,
    /// exactly the bytes <see cref="MeshToString.Write(ObjMesh, IReadOnlyList{Vec3})"/> gives
    /// encoded with <see cref="RawUtf8.Encoding"/>, the way AtomicFile's text writer writes it.
    /// It is faster for three reasons, each exact:
    /// <list type="bullet">
    /// <item>everything but the v and vn lines (faces, UVs, groups, comments: most of the file) is
    /// encoded once per template, not once per expression;</item>
    /// <item>a vertex an expression leaves where the template has it (pinned, or outside the
    /// expression's region: about 60% of the ICT head's vertices in each shape) gets the
    /// template's own line, formatted once: the same double prints the same;</item>
    /// <item>numbers are formatted straight into a byte buffer (<see cref="RoundTripNumber"/>, the
    /// text writer's formatter), with no StringBuilder, no char blocks and no encoder in between.</item>
    /// </list>
    /// Safe to use from several threads at once (each call has its own buffer).
    /// </summary>
    public sealed class ObjFileWriter
    {
        readonly ObjMesh _template;
        // The layout as pieces: Verbatim runs (encoded), or a Position/Normal line to format.
        readonly List<Piece> _pieces = new List<Piece>();
        readonly byte[] _verbatim;
        // Vertex i's line for the template's own position, and what follows x y z on it.
        readonly byte[] _neutralLines;
        readonly int[] _neutralStart;
        readonly byte[][] _extra;
        readonly Stack<byte[]> _buffers = new Stack<byte[]>();

        struct Piece
        {
            public ObjLineKind Kind;
            public int Index;       // Position/Normal: the vertex or normal; Verbatim: offset in _verbatim
            public int Length;      // Verbatim: byte count
        }

        public ObjFileWriter(ObjMesh template) : this(template, 1) { }

        /// <param name="degreeOfParallelism">How many threads may format the template's own vertex
        /// lines (the run's bound: --threads, else the cores).</param>
        public ObjFileWriter(ObjMesh template, int degreeOfParallelism)
        {
            _template = template;
            if (template.Layout == null) return; // MeshToString's canonical form, for meshes built in code
            // Each verbatim line encoded alone, then '\n': the same bytes as encoding the run (an
            // ASCII '\n' ends whatever a line leaves, a high surrogate without its pair included).
            var verbatim = new Bytes(1 << 16);
            int runStart = -1;
            void EndRun()
            {
                if (runStart < 0) return;
                _pieces.Add(new Piece { Kind = ObjLineKind.Verbatim, Index = runStart, Length = verbatim.Count - runStart });
                runStart = -1;
            }
            _extra = new byte[template.VertexCount][];
            foreach (var line in template.Layout)
            {
                if (line.Kind == ObjLineKind.Verbatim)
                {
                    if (runStart < 0) runStart = verbatim.Count;
                    verbatim.AppendText(line.Text);
                    verbatim.Append((byte)'\n');
                    continue;
                }
                EndRun();
                _pieces.Add(new Piece { Kind = line.Kind, Index = line.Index });
                if (line.Kind == ObjLineKind.Position && line.Text != null)
                    _extra[line.Index] = RawUtf8.Encoding.GetBytes(" " + line.Text);
            }
            EndRun();
            _verbatim = verbatim.Items;

            // The template's own vertex lines, in blocks formatted in parallel (80,000 numbers on
            // the ICT head, before any file can be written), then joined in order.
            var p = template.Positions;
            int blocks = Math.Max(1, Math.Min(degreeOfParallelism, p.Length / 4096));
            var blockBytes = new Bytes[blocks];
            var blockStarts = new int[blocks][];
            void FormatBlock(int k)
            {
                int from = (int)((long)p.Length * k / blocks), to = (int)((long)p.Length * (k + 1) / blocks);
                var bytes = new Bytes(40 * (to - from) + 256);
                var starts = new int[to - from];
                var line = new byte[128];
                for (int i = from; i < to; i++)
                {
                    starts[i - from] = bytes.Count;
                    int n = FormatVector(line, 0, 'v', p[i]);
                    n = AppendExtraAndNewline(ref line, n, _extra[i]);
                    bytes.Append(line, n);
                }
                blockBytes[k] = bytes;
                blockStarts[k] = starts;
            }
            if (blocks == 1) FormatBlock(0);
            else System.Threading.Tasks.Parallel.For(0, blocks, new System.Threading.Tasks.ParallelOptions { MaxDegreeOfParallelism = degreeOfParallelism }, FormatBlock);
            _neutralStart = new int[p.Length + 1];
            int total = 0;
            foreach (var bytes in blockBytes) total += bytes.Count;
            _neutralLines = new byte[total];
            int at = 0, vertex = 0;
            for (int k = 0; k < blocks; k++)
            {
                foreach (int start in blockStarts[k]) _neutralStart[vertex++] = at + start;
                Buffer.BlockCopy(blockBytes[k].Items, 0, _neutralLines, at, blockBytes[k].Count);
                at += blockBytes[k].Count;
            }
            _neutralStart[p.Length] = at;
        }

        /// <summary>A growing byte array (MemoryStream's bookkeeping, without the stream).</summary>
        sealed class Bytes
        {
            public byte[] Items;
            public int Count;

            public Bytes(int capacity) { Items = new byte[Math.Max(16, capacity)]; }

            void Room(int more)
            {
                if (Count + more <= Items.Length) return;
                Array.Resize(ref Items, Math.Max(Count + more, 2 * Items.Length));
            }

            public void Append(byte b)
            {
                Room(1);
                Items[Count++] = b;
            }

            public void Append(byte[] source, int length)
            {
                Room(length);
                Buffer.BlockCopy(source, 0, Items, Count, length);
                Count += length;
            }

            /// <summary>The text as <see cref="RawUtf8.Encoding"/> encodes it; ASCII (nearly every
            /// line of an OBJ file) copied char for char.</summary>
            public void AppendText(string text)
            {
                Room(text.Length);
                for (int i = 0; i < text.Length; i++)
                {
                    char c = text[i];
                    if (c >= 0x80)
                    {
                        // Not ASCII: this line through the encoder (raw bytes, surrogate pairs).
                        var encoded = RawUtf8.Encoding.GetBytes(text);
                        Room(encoded.Length);
                        Buffer.BlockCopy(encoded, 0, Items, Count, encoded.Length);
                        Count += encoded.Length;
                        return;
                    }
                }
                for (int i = 0; i < text.Length; i++) Items[Count + i] = (byte)text[i];
                Count += text.Length;
            }
        }

        /// <summary>Writes the template with <paramref name="positions"/> to <paramref name="stream"/>.</summary>
        public void Write(Stream stream, IReadOnlyList<Vec3> positions)
        {
            var template = _template;
            if (positions.Count != template.VertexCount)
                throw new ArgumentException($"{positions.Count} positions for a mesh of {template.VertexCount} vertices");
            // An array read directly in the per-vertex loops (no interface call per vertex).
            var points = positions as Vec3[] ?? new List<Vec3>(positions).ToArray();
            for (int i = 0; i < points.Length; i++)
                if (!points[i].IsFinite)
                    throw new ArgumentException($"vertex {i} is {points[i]}: an OBJ never gets a non-finite position");
            if (template.Layout == null)
            {
                // No file to keep (a mesh built in code): the text writer's canonical form.
                using (var w = new StreamWriter(stream, RawUtf8.Encoding, 1 << 16, leaveOpen: true))
                    MeshToString.Write(w, template, positions);
                return;
            }
            var normals = template.Normals.Length > 0 ? MeshToString.RecomputeNormals(template, positions) : template.Normals;
            var neutral = template.Positions;
            // A buffer from this writer's own pool (as many as write at once, never one per thread
            // the pool ever ran), larger than the file stream's, so that each block goes to the
            // file directly rather than through a second copy.
            byte[] rented;
            lock (_buffers) rented = _buffers.Count > 0 ? _buffers.Pop() : new byte[1 << 18];
            var buffer = rented; // AppendExtraAndNewline may swap in a larger one for a very long extra
            try
            {
                int at = 0;
                var pieces = _pieces;
                for (int k = 0; k < pieces.Count; k++)
                {
                    var piece = pieces[k];
                    if (buffer.Length - at < 256) { stream.Write(buffer, 0, at); at = 0; }
                    switch (piece.Kind)
                    {
                        case ObjLineKind.Verbatim:
                            if (piece.Length > buffer.Length - at)
                            {
                                stream.Write(buffer, 0, at);
                                at = 0;
                                stream.Write(_verbatim, piece.Index, piece.Length);
                            }
                            else
                            {
                                Buffer.BlockCopy(_verbatim, piece.Index, buffer, at, piece.Length);
                                at += piece.Length;
                            }
                            break;
                        case ObjLineKind.Position:
                        {
                            int v = piece.Index;
                            var p = points[v];
                            if (SameBits(p, neutral[v]))
                            {
                                // This line and the unmoved vertices that follow it, one block of
                                // the template's own lines (they lie in vertex order there).
                                int start = _neutralStart[v], next = v + 1;
                                while (k + 1 < pieces.Count && pieces[k + 1].Kind == ObjLineKind.Position && pieces[k + 1].Index == next &&
                                       SameBits(points[next], neutral[next]))
                                {
                                    k++;
                                    next++;
                                }
                                int length = _neutralStart[next] - start;
                                if (length > buffer.Length - at) { stream.Write(buffer, 0, at); at = 0; }
                                if (length > buffer.Length) stream.Write(_neutralLines, start, length);
                                else { Buffer.BlockCopy(_neutralLines, start, buffer, at, length); at += length; }
                            }
                            else
                            {
                                at = FormatVector(buffer, at, 'v', p);
                                var extra = _extra[v];
                                if (extra != null && extra.Length + 1 > buffer.Length - at) { stream.Write(buffer, 0, at); at = 0; }
                                at = AppendExtraAndNewline(ref buffer, at, extra);
                            }
                            break;
                        }
                        default: // Normal
                            at = FormatVector(buffer, at, 'n', normals[piece.Index]);
                            buffer[at++] = (byte)'\n';
                            break;
                    }
                }
                stream.Write(buffer, 0, at);
            }
            finally { lock (_buffers) _buffers.Push(rented); }
        }

        /// <summary>Bitwise: -0 and 0 print alike, but only an identical double is sure to print alike.</summary>
        static bool SameBits(Vec3 p, Vec3 q) =>
            BitConverter.DoubleToInt64Bits(p.X) == BitConverter.DoubleToInt64Bits(q.X) &&
            BitConverter.DoubleToInt64Bits(p.Y) == BitConverter.DoubleToInt64Bits(q.Y) &&
            BitConverter.DoubleToInt64Bits(p.Z) == BitConverter.DoubleToInt64Bits(q.Z);

        /// <summary>"v x y z" (or "vn x y z") at <paramref name="at"/>; needs 3 × 32 + 4 bytes free.</summary>
        static int FormatVector(byte[] buffer, int at, char kind, Vec3 v)
        {
            buffer[at++] = (byte)'v';
            if (kind == 'n') buffer[at++] = (byte)'n';
            buffer[at++] = (byte)' ';
            at = RoundTripNumber.Format(buffer, at, v.X);
            buffer[at++] = (byte)' ';
            at = RoundTripNumber.Format(buffer, at, v.Y);
            buffer[at++] = (byte)' ';
            return RoundTripNumber.Format(buffer, at, v.Z);
        }

        static int AppendExtraAndNewline(ref byte[] buffer, int at, byte[] extra)
        {
            if (extra != null)
            {
                if (at + extra.Length + 1 > buffer.Length) Array.Resize(ref buffer, at + extra.Length + 1);
                Buffer.BlockCopy(extra, 0, buffer, at, extra.Length);
                at += extra.Length;
            }
            buffer[at++] = (byte)'\n';
            return at;
        }
    }
}
