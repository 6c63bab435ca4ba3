using System;
using System.Collections.Generic;
using System.Globalization;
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
    /// <item>numbers are formatted straight into a byte buffer (the same "R" formatting, narrowed
    /// from ASCII chars), with no StringBuilder, no char blocks and no encoder in between.</item>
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

        struct Piece
        {
            public ObjLineKind Kind;
            public int Index;       // Position/Normal: the vertex or normal; Verbatim: offset in _verbatim
            public int Length;      // Verbatim: byte count
        }

        public ObjFileWriter(ObjMesh template)
        {
            _template = template;
            if (template.Layout == null) return; // MeshToString's canonical form, for meshes built in code
            var verbatim = new MemoryStream();
            var text = new System.Text.StringBuilder();
            void EndRun()
            {
                if (text.Length == 0) return;
                var bytes = RawUtf8.Encoding.GetBytes(text.ToString());
                _pieces.Add(new Piece { Kind = ObjLineKind.Verbatim, Index = (int)verbatim.Length, Length = bytes.Length });
                verbatim.Write(bytes, 0, bytes.Length);
                text.Clear();
            }
            _extra = new byte[template.VertexCount][];
            foreach (var line in template.Layout)
            {
                if (line.Kind == ObjLineKind.Verbatim) { text.Append(line.Text).Append('\n'); continue; }
                EndRun();
                _pieces.Add(new Piece { Kind = line.Kind, Index = line.Index });
                if (line.Kind == ObjLineKind.Position && line.Text != null)
                    _extra[line.Index] = RawUtf8.Encoding.GetBytes(" " + line.Text);
            }
            EndRun();
            _verbatim = verbatim.ToArray();

            var p = template.Positions;
            _neutralStart = new int[p.Length + 1];
            var lines = new byte[128];
            var all = new MemoryStream(p.Length * 40);
            for (int i = 0; i < p.Length; i++)
            {
                _neutralStart[i] = (int)all.Length;
                int n = FormatVector(lines, 0, 'v', p[i]);
                n = AppendExtraAndNewline(ref lines, n, _extra[i]);
                all.Write(lines, 0, n);
            }
            _neutralStart[p.Length] = (int)all.Length;
            _neutralLines = all.ToArray();
        }

        /// <summary>Writes the template with <paramref name="positions"/> to <paramref name="stream"/>.</summary>
        public void Write(Stream stream, IReadOnlyList<Vec3> positions)
        {
            var template = _template;
            if (positions.Count != template.VertexCount)
                throw new ArgumentException($"{positions.Count} positions for a mesh of {template.VertexCount} vertices");
            for (int i = 0; i < positions.Count; i++)
                if (!positions[i].IsFinite)
                    throw new ArgumentException($"vertex {i} is {positions[i]}: an OBJ never gets a non-finite position");
            if (template.Layout == null)
            {
                // No file to keep (a mesh built in code): the text writer's canonical form.
                using (var w = new StreamWriter(stream, RawUtf8.Encoding, 1 << 16, leaveOpen: true))
                    MeshToString.Write(w, template, positions);
                return;
            }
            var normals = template.Normals.Length > 0 ? MeshToString.RecomputeNormals(template, positions) : template.Normals;
            var neutral = template.Positions;
            var buffer = new byte[1 << 16];
            int at = 0;
            foreach (var piece in _pieces)
            {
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
                        var p = positions[v];
                        var q = neutral[v];
                        // Bitwise: -0 and 0 print alike, but only an identical double is sure to print alike.
                        if (BitConverter.DoubleToInt64Bits(p.X) == BitConverter.DoubleToInt64Bits(q.X) &&
                            BitConverter.DoubleToInt64Bits(p.Y) == BitConverter.DoubleToInt64Bits(q.Y) &&
                            BitConverter.DoubleToInt64Bits(p.Z) == BitConverter.DoubleToInt64Bits(q.Z))
                        {
                            int start = _neutralStart[v], length = _neutralStart[v + 1] - start;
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

        /// <summary>"v x y z" (or "vn x y z") at <paramref name="at"/>; needs 3 × 32 + 4 bytes free.</summary>
        static int FormatVector(byte[] buffer, int at, char kind, Vec3 v)
        {
            buffer[at++] = (byte)'v';
            if (kind == 'n') buffer[at++] = (byte)'n';
            buffer[at++] = (byte)' ';
            at = FormatNumber(buffer, at, v.X);
            buffer[at++] = (byte)' ';
            at = FormatNumber(buffer, at, v.Y);
            buffer[at++] = (byte)' ';
            return FormatNumber(buffer, at, v.Z);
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

        /// <summary>
        /// <see cref="MeshToString.AppendNumber"/>'s text as ASCII bytes: shortest round-trip ("R"),
        /// invariant culture, "-0" as "0". At most 32 bytes ("-1.2345678901234567E-308" is 24).
        /// </summary>
        public static int FormatNumber(byte[] buffer, int at, double value)
        {
            if (value == 0) value = 0; // prints "-0" as "0"
            Span<char> chars = stackalloc char[32];
            if (value.TryFormat(chars, out int written, "R", CultureInfo.InvariantCulture))
            {
                for (int k = 0; k < written; k++) buffer[at + k] = (byte)chars[k];
                return at + written;
            }
            var text = value.ToString("R", CultureInfo.InvariantCulture); // never longer than 32 on .NET; Mono's own "R"
            for (int k = 0; k < text.Length; k++) buffer[at + k] = (byte)text[k];
            return at + text.Length;
        }
    }
}
