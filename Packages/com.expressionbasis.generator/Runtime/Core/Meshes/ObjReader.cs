using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// Wavefront OBJ reader. Reads v, vt, vn and f (every index form: v, v/vt, v//vn, v/vt/vn,
    /// negative indices, triangles, quads, n-gons) and keeps every other statement (o, g, s,
    /// usemtl, mtllib, comments) for writing back. Numbers are parsed with the invariant culture
    /// whatever the thread's culture. Text is UTF-8; bytes that are not (a Latin-1 comment) are
    /// kept as <see cref="IO.RawUtf8"/> stand-ins, so that the writer gives them back as they were.
    /// Hand-written: no NuGet OBJ parser keeps the file's layout for
    /// round-tripping, and the ICT head's 59 files must parse in well under a second.
    /// </summary>
    internal static class ObjReader
    {
        /// <param name="buffers">Where the file's bytes go: a run reading many files passes one
        /// pool, holding at most one buffer per file read at once; null allocates one for this file.</param>
        public static ObjMesh ReadFile(string path, bool keepLayout, ReadBuffers buffers = null) => ReadFile(path, keepLayout, buffers, false);

        /// <summary>A source expression's positions, checked as <see cref="ReadFile(string, bool, ReadBuffers)"/>
        /// checks them (same errors), without building the arrays the job would throw away.</summary>
        public static Vec3[] ReadPositions(string path, ReadBuffers buffers) => ReadFile(path, false, buffers, true).Positions;

        static ObjMesh ReadFile(string path, bool keepLayout, ReadBuffers buffers, bool positionsOnly)
        {
            int length;
            byte[] bytes = null;
            try
            {
                try
                {
                    using (var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, 1, FileOptions.SequentialScan))
                    {
                        long size = stream.Length;
                        if (size > int.MaxValue / 2) throw new ObjFormatException(path, 0, $"is {size} bytes: too large for an OBJ mesh");
                        length = (int)size;
                        bytes = buffers != null ? buffers.Rent(length) : new byte[Math.Max(length, 1)];
                        int read = 0;
                        while (read < length)
                        {
                            int r = stream.Read(bytes, read, length - read);
                            if (r <= 0) break;
                            read += r;
                        }
                        length = read;
                    }
                }
                catch (IOException e)
                {
                    throw new ObjFormatException(path, 0, "cannot be read: " + e.Message);
                }
                catch (UnauthorizedAccessException e)
                {
                    throw new ObjFormatException(path, 0, "cannot be read: " + e.Message);
                }
                int offset = length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF ? 3 : 0;
                // Without the layout, nearly every file takes the byte path, which checks the
                // coordinates too; whatever it cannot read exactly as the text path would (errors
                // included, and a coordinate out of range, whose line it does not keep) the text path reads.
                ObjMesh mesh = null;
                if (!keepLayout)
                {
                    var builder = buffers?.RentBuilder(length / 40);
                    try { mesh = ObjByteReader.TryParse(bytes, offset, length - offset, path, builder, positionsOnly); }
                    finally { if (builder != null) buffers.Return(builder); }
                }
                if (mesh == null)
                {
                    var positionLines = new List<int>();
                    CheckNotBinary(bytes, length, path);
                    // Bytes that are not UTF-8 (a Latin-1 comment, a Shift-JIS group name) are kept as
                    // RawUtf8's stand-in chars, so the writer gives them back byte for byte.
                    char[] chars = null;
                    int charCount = RawUtf8.Decode(bytes, offset, length - offset, ref chars);
                    mesh = Parse(new ReadOnlyMemory<char>(chars, 0, charCount), path, keepLayout, positionLines);
                    CoordinateRange.Check(mesh, path, positionLines);
                }
                return mesh;
            }
            finally
            {
                if (buffers != null && bytes != null) buffers.Return(bytes);
            }
        }

        static void CheckNotBinary(byte[] bytes, int length, string name)
        {
            int line = 1;
            for (int i = 0; i < length; i++)
            {
                byte b = bytes[i];
                if (b >= 0x20) continue;
                if (b == (byte)'\n' || (b == (byte)'\r' && (i + 1 >= length || bytes[i + 1] != (byte)'\n'))) line++;
                else if (b != (byte)'\t' && b != (byte)'\r' && b != 0x0C)
                    throw new ObjFormatException(name, line, $"binary data (byte 0x{b:X2} at offset {i}): not an OBJ text file");
            }
        }

        public static ObjMesh Parse(string text, string name, bool keepLayout) => Parse(text.AsMemory(), name, keepLayout, null);

        /// <summary><paramref name="positionLines"/>, when given, receives each `v` line's number.</summary>
        static ObjMesh Parse(ReadOnlyMemory<char> memory, string name, bool keepLayout, List<int> positionLines)
        {
            var text = memory.Span;
            if (text.IndexOf('\0') >= 0)
                throw new ObjFormatException(name, LineOf(text, text.IndexOf('\0')), "binary data (NUL character): not an OBJ text file");

            var b = new ObjMeshBuilder(name);
            var layout = keepLayout ? new List<ObjLine>() : null;
            var pending = new List<(int index, int line, char kind)>(); // positive indices checked at the end
            int pos = 0, lineNo = 0;
            var joined = new StringBuilder();

            while (pos < text.Length)
            {
                // One logical line: physical lines joined where they end in a backslash.
                int startLine = lineNo + 1;
                string logical = null;
                ReadOnlySpan<char> span;
                joined.Clear();
                bool continued;
                do
                {
                    // A line ends at LF, CRLF or a lone CR (classic Mac OS files, which read as one
                    // line, "no faces", before issue 7); next is where the following line starts.
                    int end = text.Slice(pos).IndexOfAny('\n', '\r'), next;
                    if (end < 0) { end = text.Length; next = end + 1; }
                    else
                    {
                        end += pos;
                        next = text[end] == '\r' && end + 1 < text.Length && text[end + 1] == '\n' ? end + 2 : end + 1;
                    }
                    int stop = end;
                    lineNo++;
                    continued = stop > pos && text[stop - 1] == '\\';
                    if (continued || joined.Length > 0)
                    {
                        joined.Append(text.Slice(pos, continued ? stop - pos - 1 : stop - pos));
                        if (continued) joined.Append(' ');
                    }
                    else
                    {
                        logical = null;
                        span = text.Slice(pos, stop - pos);
                        pos = next;
                        goto Parsed;
                    }
                    pos = next;
                } while (continued && pos <= text.Length);
                logical = joined.ToString();
                span = logical.AsSpan();
            Parsed:
                ParseLine(span, logical, name, startLine, b, layout, pending, positionLines);
            }

            if (b.PositionCount == 0)
                throw new ObjFormatException(name, Math.Max(1, lineNo), text.Trim().IsEmpty
                    ? "empty file: no vertices and no faces"
                    : "no vertex positions ('v' lines): not a mesh");
            var mesh = b.Build(layout);
            if (mesh.FaceCount == 0)
                throw new ObjFormatException(name, Math.Max(1, lineNo), "no faces ('f' lines): a mesh needs faces");
            foreach (var (index, line, kind) in pending)
            {
                int count = kind == 'v' ? mesh.Positions.Length : kind == 't' ? mesh.TexCoords.Length / 2 : mesh.Normals.Length;
                if (index >= count)
                    throw new ObjFormatException(name, line,
                        $"face refers to {KindName(kind)} {index + 1}, but the file has only {count}");
            }
            return mesh;
        }

        static string KindName(char kind) => kind == 'v' ? "vertex" : kind == 't' ? "texture coordinate" : "normal";

        static int LineOf(ReadOnlySpan<char> text, int offset)
        {
            int line = 1;
            for (int i = 0; i < offset; i++)
                if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.Length || text[i + 1] != '\n'))) line++;
            return line;
        }

        static void ParseLine(ReadOnlySpan<char> line, string logical, string name, int lineNo, ObjMeshBuilder b,
                              List<ObjLine> layout, List<(int, int, char)> pending, List<int> positionLines)
        {
            var rest = line.TrimStart();
            if (rest.Length == 0 || rest[0] == '#')
            {
                layout?.Add(new ObjLine(ObjLineKind.Verbatim, -1, logical ?? line.ToString()));
                return;
            }
            var keyword = NextToken(ref rest);
            // A '#' after the data starts a trailing comment (some exporters write "f 1 2 3 # quad 7").
            int hash = rest.IndexOf('#');
            if (hash >= 0 && !keyword.SequenceEqual("mtllib".AsSpan()) && !keyword.SequenceEqual("usemtl".AsSpan())
                && !keyword.SequenceEqual("o".AsSpan()) && !keyword.SequenceEqual("g".AsSpan()))
                rest = rest.Slice(0, hash);
            if (keyword.SequenceEqual("v".AsSpan()))
            {
                double x = ReadNumber(ref rest, name, lineNo, "vertex position x");
                double y = ReadNumber(ref rest, name, lineNo, "vertex position y");
                double z = ReadNumber(ref rest, name, lineNo, "vertex position z");
                var extra = rest.Trim(); // the writer puts back the one space before it
                layout?.Add(new ObjLine(ObjLineKind.Position, b.PositionCount, extra.Length > 0 ? extra.ToString() : null));
                positionLines?.Add(lineNo);
                b.AddPosition(new Vec3(x, y, z));
            }
            else if (keyword.SequenceEqual("vt".AsSpan()))
            {
                double u = ReadNumber(ref rest, name, lineNo, "texture coordinate u");
                double v = rest.TrimStart().Length > 0 ? ReadNumber(ref rest, name, lineNo, "texture coordinate v") : 0;
                layout?.Add(new ObjLine(ObjLineKind.Verbatim, -1, logical ?? line.ToString()));
                b.AddTexCoord(u, v);
            }
            else if (keyword.SequenceEqual("vn".AsSpan()))
            {
                double x = ReadNumber(ref rest, name, lineNo, "normal x");
                double y = ReadNumber(ref rest, name, lineNo, "normal y");
                double z = ReadNumber(ref rest, name, lineNo, "normal z");
                layout?.Add(new ObjLine(ObjLineKind.Normal, b.NormalCount, null));
                b.AddNormal(new Vec3(x, y, z));
            }
            else if (keyword.SequenceEqual("f".AsSpan()))
            {
                ParseFace(rest, name, lineNo, b, pending);
                layout?.Add(new ObjLine(ObjLineKind.Verbatim, -1, logical ?? line.ToString()));
            }
            else
            {
                if (keyword.SequenceEqual("usemtl".AsSpan())) b.UseMaterial(rest.Trim().ToString());
                else if (keyword.SequenceEqual("g".AsSpan()) || keyword.SequenceEqual("o".AsSpan())) b.UseGroup(rest.Trim().ToString());
                layout?.Add(new ObjLine(ObjLineKind.Verbatim, -1, logical ?? line.ToString()));
            }
        }

        static void ParseFace(ReadOnlySpan<char> rest, string name, int lineNo, ObjMeshBuilder b, List<(int, int, char)> pending)
        {
            int corners = 0;
            bool? hasT = null, hasN = null;
            while (true)
            {
                var token = NextToken(ref rest);
                if (token.Length == 0) break;
                int s1 = token.IndexOf('/');
                var pv = s1 < 0 ? token : token.Slice(0, s1);
                ReadOnlySpan<char> pt = default, pn = default;
                if (s1 >= 0)
                {
                    var after = token.Slice(s1 + 1);
                    int s2 = after.IndexOf('/');
                    pt = s2 < 0 ? after : after.Slice(0, s2);
                    if (s2 >= 0) pn = after.Slice(s2 + 1);
                }
                int v = ResolveIndex(pv, b.PositionCount, name, lineNo, 'v', token, pending);
                int t = pt.Length > 0 ? ResolveIndex(pt, b.TexCoordCount, name, lineNo, 't', token, pending) : -1;
                int n = pn.Length > 0 ? ResolveIndex(pn, b.NormalCount, name, lineNo, 'n', token, pending) : -1;
                if (hasT == null) { hasT = t >= 0; hasN = n >= 0; }
                else if (hasT != (t >= 0) || hasN != (n >= 0))
                    throw new ObjFormatException(name, lineNo, $"face corner '{Excerpt.Of(token)}' uses another index form than the face's first corner");
                b.AddCorner(v, t, n);
                corners++;
            }
            if (corners < 3)
                throw new ObjFormatException(name, lineNo, $"face has {corners} {(corners == 1 ? "vertex" : "vertices")}; a face needs at least 3");
            b.EndFace(lineNo);
        }

        static int ResolveIndex(ReadOnlySpan<char> s, int countSoFar, string name, int lineNo, char kind,
                                ReadOnlySpan<char> token, List<(int, int, char)> pending)
        {
            if (!int.TryParse(s, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int i))
                throw new ObjFormatException(name, lineNo, $"malformed {KindName(kind)} index '{Excerpt.Of(s)}' in face corner '{Excerpt.Of(token)}'");
            if (i == 0)
                throw new ObjFormatException(name, lineNo, $"{KindName(kind)} index 0 in face corner '{Excerpt.Of(token)}': OBJ indices start at 1 (or count back from -1)");
            if (i < 0)
            {
                int r = countSoFar + i;
                if (r < 0)
                    throw new ObjFormatException(name, lineNo,
                        $"relative {KindName(kind)} index {i} in face corner '{Excerpt.Of(token)}' reaches before the first {KindName(kind)} ({countSoFar} defined so far)");
                return r;
            }
            if (i > countSoFar) pending.Add((i - 1, lineNo, kind));
            return i - 1;
        }

        static readonly double[] PowersOf10 =
        {
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
        };

        /// <summary>
        /// Clinger's fast path: a decimal whose significant digits make an integer m ≤ 2^53 (so at
        /// most 16 digits; exact as a double) and a power of ten within 10^±22 (exact too) is
        /// m × 10^e or m / 10^−e, one correctly rounded IEEE operation on two exact doubles, hence
        /// exactly what double.Parse returns. Everything else (more digits, other syntax, errors)
        /// goes to double.Parse. Reading the ICT head's 59 files is mostly this; a file our writer
        /// wrote (shortest round-trip, 16–17 digits) is about half this.
        /// </summary>
        internal static bool TryParseFast(ReadOnlySpan<char> s, out double value)
        {
            value = 0;
            int i = 0, n = s.Length;
            bool negative = false;
            if (i < n && (s[i] == '-' || s[i] == '+')) { negative = s[i] == '-'; i++; }
            ulong mantissa = 0;
            int significant = 0, exponent = 0, digits = 0;
            for (; i < n && (uint)(s[i] - '0') <= 9; i++, digits++)
            {
                if (mantissa == 0 && s[i] == '0') continue;
                if (++significant > 16) return false;
                mantissa = mantissa * 10 + (ulong)(s[i] - '0');
            }
            if (i < n && s[i] == '.')
            {
                for (i++; i < n && (uint)(s[i] - '0') <= 9; i++, digits++)
                {
                    exponent--;
                    if (mantissa == 0 && s[i] == '0') continue;
                    if (++significant > 16) return false;
                    mantissa = mantissa * 10 + (ulong)(s[i] - '0');
                }
            }
            if (digits == 0) return false;
            if (i < n && (s[i] == 'e' || s[i] == 'E'))
            {
                i++;
                bool negativeExponent = false;
                if (i < n && (s[i] == '-' || s[i] == '+')) { negativeExponent = s[i] == '-'; i++; }
                int e = 0, expDigits = 0;
                for (; i < n && (uint)(s[i] - '0') <= 9; i++, expDigits++)
                {
                    if (e > 10000) return false;
                    e = e * 10 + (s[i] - '0');
                }
                if (expDigits == 0) return false;
                exponent += negativeExponent ? -e : e;
            }
            if (i != n) return false;
            return FastValue(mantissa, exponent, negative, out value);
        }

        /// <summary>The fast path's m × 10^e, exact where the path applies; false elsewhere.</summary>
        internal static bool FastValue(ulong mantissa, int exponent, bool negative, out double value)
        {
            value = 0;
            if (mantissa > 1UL << 53) return false; // 16 digits may not be exact as a double
            double m = mantissa;
            if (mantissa == 0) value = 0;
            else if (exponent == 0) value = m;
            else if (exponent > 0 && exponent <= 22) value = m * PowersOf10[exponent];
            else if (exponent < 0 && exponent >= -22) value = m / PowersOf10[-exponent];
            else return false;
            if (negative) value = -value;
            return true;
        }

        static ReadOnlySpan<char> NextToken(ref ReadOnlySpan<char> s)
        {
            int i = 0;
            while (i < s.Length && char.IsWhiteSpace(s[i])) i++;
            int j = i;
            while (j < s.Length && !char.IsWhiteSpace(s[j])) j++;
            var token = s.Slice(i, j - i);
            s = s.Slice(j);
            return token;
        }

        static double ReadNumber(ref ReadOnlySpan<char> rest, string name, int lineNo, string what)
        {
            var token = NextToken(ref rest);
            if (token.Length == 0)
                throw new ObjFormatException(name, lineNo, $"missing {what}");
            if (!TryParseFast(token, out double value) &&
                !double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out value))
                throw new ObjFormatException(name, lineNo, $"malformed number '{Excerpt.Of(token)}' in {what}");
            if (double.IsNaN(value) || double.IsInfinity(value))
                throw new ObjFormatException(name, lineNo, $"{what} is '{Excerpt.Of(token)}': numbers must be finite");
            return value;
        }
    }
}
