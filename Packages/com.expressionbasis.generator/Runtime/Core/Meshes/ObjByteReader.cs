using System;
using System.Collections.Generic;
using System.Globalization;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// The reader's fast path for a file read without its layout (source neutral and expressions):
    /// parses the UTF-8 bytes in place, with no decoding to chars, no per-line strings and no
    /// per-line spans of spans. It takes only what it can read exactly as
    /// <see cref="ObjReader"/>'s text path would (plain ASCII statements separated by spaces, tabs
    /// or form feeds; v, vt, vn, f, usemtl, g, o; comments in any bytes) and gives up, returning
    /// null, at anything else: a backslash continuation, a '#' after data, a byte that is not
    /// ASCII outside a comment, a control byte, a number or index that does not parse, a face
    /// whose corners differ in form, a forward index past the end. The text path then reads the
    /// whole file again, so every error keeps its file, line and wording, and every unusual file
    /// reads as before. Reading the ICT head's 59 files is almost all this path.
    /// </summary>
    internal static class ObjByteReader
    {
        const byte Space = (byte)' ', Tab = (byte)'\t', FormFeed = 0x0C, Lf = (byte)'\n', Cr = (byte)'\r';

        /// <summary>The mesh in <paramref name="bytes"/>[start, start + length), checked against
        /// <see cref="CoordinateRange"/>, or null where the text path must read it (also where a
        /// coordinate is out of range: the text path names its line).</summary>
        public static ObjMesh TryParse(byte[] bytes, int start, int length, string name) =>
            TryParse(bytes, start, length, name, null, false);

        /// <param name="builder">A builder to reuse (cleared first), or null for a new one.</param>
        /// <param name="positionsOnly">A mesh with only its name and positions (a source expression's read).</param>
        public static ObjMesh TryParse(byte[] bytes, int start, int length, string name, ObjMeshBuilder builder, bool positionsOnly)
        {
            // About 40 bytes a statement in exported OBJ files: enough room that the lists rarely grow.
            var b = builder ?? new ObjMeshBuilder(name, length / 40);
            b.Clear(name, positionsOnly);
            int end = start + length;
            int pos = start, lineNo = 0;
            // One pass: each statement is parsed where it lies and its line's end checked after it
            // (control bytes, a lone CR and a continuation send the file to the text path).
            while (pos < end)
            {
                lineNo++;
                if (!ParseLine(bytes, pos, ref pos, end, lineNo, b)) return null;
            }
            // No vertices, no faces, a forward reference past the end: the text path's errors.
            if (b.PositionCount == 0 || b.FaceCount == 0 || !b.CornersInRange()) return null;
            if (positionsOnly)
            {
                var positions = b.CheckedPositions();
                return positions != null ? new ObjMesh { Name = name, Positions = positions } : null;
            }
            var mesh = b.Build(null);
            return CoordinateRange.Within(mesh) ? mesh : null;
        }

        static bool IsBlank(byte c) => c == Space || c == Tab || c == FormFeed;

        /// <summary>
        /// From <paramref name="i"/> to the end of the line starting at <paramref name="lineStart"/>:
        /// false at a control byte other than tab and form feed, a lone CR (classic Mac OS line
        /// ends), a line ending in a backslash (a continuation), and, unless the line is a comment,
        /// at a byte that only a comment may hold (not ASCII, or '#': a trailing comment).
        /// <paramref name="i"/> ends at the next line's start, <paramref name="stop"/> at this one's end.
        /// </summary>
        static bool LineEnd(byte[] s, int lineStart, ref int i, int end, bool comment, out int stop)
        {
            while (true)
            {
                if (i == end) { stop = end; break; }
                byte c = s[i];
                if (c >= 0x20)
                {
                    if (!comment && (c >= 0x80 || c == (byte)'#')) { stop = i; return false; }
                    i++;
                    continue;
                }
                if (c == Lf) { stop = i; i++; break; }
                if (c == Cr && i + 1 < end && s[i + 1] == Lf) { stop = i; i += 2; break; }
                if (c != Tab && c != FormFeed) { stop = i; return false; } // binary data, or a lone CR
                i++;
            }
            return !(stop > lineStart && s[stop - 1] == (byte)'\\');
        }

        /// <summary>The line at <paramref name="lineStart"/>; <paramref name="next"/> becomes the
        /// next line's start. False where the text path must read the file.</summary>
        static bool ParseLine(byte[] s, int lineStart, ref int next, int end, int lineNo, ObjMeshBuilder b)
        {
            int i = lineStart, stop;
            while (i < end && IsBlank(s[i])) i++;
            if (i == end || s[i] < 0x20 || s[i] == (byte)'#') // blank, or a comment in any bytes
            {
                bool ok = LineEnd(s, lineStart, ref i, end, true, out stop);
                next = i;
                return ok;
            }
            // A statement: plain ASCII and no '#' (a trailing comment), else the text path reads it.
            int k0 = i;
            while (i < end && s[i] > Space) i++;
            int keyLength = i - k0;
            byte k1 = s[k0], k2 = keyLength > 1 ? s[k0 + 1] : (byte)0;
            if (keyLength == 1 && k1 == (byte)'v')
            {
                if (!Number(s, ref i, end, out double x) || !Number(s, ref i, end, out double y) || !Number(s, ref i, end, out double z))
                    return false;
                b.AddPosition(new Vec3(x, y, z));
            }
            else if (keyLength == 1 && k1 == (byte)'f')
            {
                if (!Face(s, ref i, end, lineNo, b)) return false;
            }
            else if (keyLength == 2 && k1 == (byte)'v' && k2 == (byte)'t')
            {
                if (!Number(s, ref i, end, out double u)) return false;
                int j = i;
                while (j < end && IsBlank(s[j])) j++;
                double v = 0;
                if (j < end && s[j] > Space && !Number(s, ref i, end, out v)) return false;
                b.AddTexCoord(u, v);
            }
            else if (keyLength == 2 && k1 == (byte)'v' && k2 == (byte)'n')
            {
                if (!Number(s, ref i, end, out double x) || !Number(s, ref i, end, out double y) || !Number(s, ref i, end, out double z))
                    return false;
                b.AddNormal(new Vec3(x, y, z));
            }
            else if (keyLength == 6 && Matches(s, k0, "usemtl"))
            {
                int from = i;
                if (!LineEnd(s, lineStart, ref i, end, false, out stop)) return false;
                next = i;
                b.UseMaterial(Trimmed(s, from, stop));
                return true;
            }
            else if (keyLength == 1 && (k1 == (byte)'g' || k1 == (byte)'o'))
            {
                int from = i;
                if (!LineEnd(s, lineStart, ref i, end, false, out stop)) return false;
                next = i;
                b.UseGroup(Trimmed(s, from, stop));
                return true;
            }
            // Every other statement (mtllib, s, l, ...) is kept only in the layout, which is not read
            // here; what follows a statement's data (a w, vertex colours) is passed over, as the text path does.
            bool fine = LineEnd(s, lineStart, ref i, end, false, out stop);
            next = i;
            return fine;
        }

        static bool Matches(byte[] s, int at, string keyword)
        {
            for (int k = 0; k < keyword.Length; k++) if (s[at + k] != keyword[k]) return false;
            return true;
        }

        static string Trimmed(byte[] s, int i, int stop)
        {
            while (i < stop && IsBlank(s[i])) i++;
            while (stop > i && IsBlank(s[stop - 1])) stop--;
            var chars = new char[stop - i];
            for (int k = 0; k < chars.Length; k++) chars[k] = (char)s[i + k];
            return new string(chars);
        }

        /// <summary>The corners of an `f` line from <paramref name="i"/>, which ends at the first
        /// byte after them that is neither blank nor part of a corner (the line's end).</summary>
        static bool Face(byte[] s, ref int i, int end, int lineNo, ObjMeshBuilder b)
        {
            int corners = 0;
            bool hasT = false, hasN = false;
            while (true)
            {
                while (i < end && IsBlank(s[i])) i++;
                if (i == end || s[i] < Space) break;
                if (!Index(s, ref i, end, b.PositionCount, out int v)) return false;
                int t = -1, n = -1;
                if (i < end && s[i] == (byte)'/')
                {
                    i++;
                    if (i < end && s[i] != (byte)'/' && s[i] > Space && !Index(s, ref i, end, b.TexCoordCount, out t)) return false;
                    if (i < end && s[i] == (byte)'/')
                    {
                        i++;
                        if (i < end && s[i] > Space && !Index(s, ref i, end, b.NormalCount, out n)) return false;
                    }
                }
                if (i < end && s[i] > Space) return false; // "1/2/3/4", "1x": the text path's error
                if (corners == 0) { hasT = t >= 0; hasN = n >= 0; }
                else if (hasT != (t >= 0) || hasN != (n >= 0)) return false;
                b.AddCorner(v, t, n);
                corners++;
            }
            if (corners < 3) return false;
            b.EndFace(lineNo);
            return true;
        }

        /// <summary>An OBJ index as int.TryParse(AllowLeadingSign) reads it, resolved to 0-based;
        /// false for 0, overflow, a relative index before the first element, or no digits.</summary>
        static bool Index(byte[] s, ref int i, int stop, int countSoFar, out int index)
        {
            index = 0;
            bool negative = false;
            if (i < stop && (s[i] == (byte)'-' || s[i] == (byte)'+')) { negative = s[i] == (byte)'-'; i++; }
            long value = 0;
            int digits = 0;
            for (; i < stop && (uint)(s[i] - '0') <= 9; i++, digits++)
            {
                value = value * 10 + (s[i] - '0');
                if (value > int.MaxValue) return false;
            }
            if (digits == 0 || value == 0) return false;
            if (negative)
            {
                long r = countSoFar - value;
                if (r < 0) return false;
                index = (int)r;
            }
            else index = (int)(value - 1); // past the end is checked once all elements are read
            return true;
        }

        /// <summary>The next blank-separated token as a finite number, parsed as the text path
        /// parses it (<see cref="ObjReader.TryParseFast"/>, else double.TryParse, invariant). The
        /// fast path reads the digits where they lie; a token it does not take is read again whole.</summary>
        static bool Number(byte[] s, ref int i, int end, out double value)
        {
            while (i < end && IsBlank(s[i])) i++;
            int a = i;
            if (TryParseFast(s, ref i, end, out value) && (i == end || s[i] <= Space)) return true; // finite: ≤ 2^53 × 10^22
            i = a;
            while (i < end && s[i] > Space) i++;
            int n = i - a;
            if (n == 0 || n > 256) return false;
            Span<char> chars = stackalloc char[n];
            for (int k = 0; k < n; k++)
            {
                byte c = s[a + k];
                if (c >= 0x80 || c == (byte)'#') return false; // UTF-8 or a comment: the text path's to read
                chars[k] = (char)c;
            }
            if (!double.TryParse(chars, NumberStyles.Float, CultureInfo.InvariantCulture, out value)) return false;
            return !double.IsNaN(value) && !double.IsInfinity(value);
        }

        /// <summary><see cref="ObjReader.TryParseFast"/> on the bytes from <paramref name="i"/>: the
        /// same Clinger fast path, the same answers. It stops at the first byte that is not part of
        /// the number; the caller checks that the token ends there.</summary>
        static bool TryParseFast(byte[] s, ref int i, int n, out double value)
        {
            value = 0;
            bool negative = false;
            if (i < n && (s[i] == (byte)'-' || s[i] == (byte)'+')) { negative = s[i] == (byte)'-'; i++; }
            ulong mantissa = 0;
            int significant = 0, exponent = 0, digits = 0;
            for (; i < n && (uint)(s[i] - '0') <= 9; i++, digits++)
            {
                if (mantissa == 0 && s[i] == (byte)'0') continue;
                if (++significant > 16) return false;
                mantissa = mantissa * 10 + (ulong)(s[i] - '0');
            }
            if (i < n && s[i] == (byte)'.')
            {
                for (i++; i < n && (uint)(s[i] - '0') <= 9; i++, digits++)
                {
                    exponent--;
                    if (mantissa == 0 && s[i] == (byte)'0') continue;
                    if (++significant > 16) return false;
                    mantissa = mantissa * 10 + (ulong)(s[i] - '0');
                }
            }
            if (digits == 0) return false;
            if (i < n && (s[i] == (byte)'e' || s[i] == (byte)'E'))
            {
                i++;
                bool negativeExponent = false;
                if (i < n && (s[i] == (byte)'-' || s[i] == (byte)'+')) { negativeExponent = s[i] == (byte)'-'; i++; }
                int e = 0, expDigits = 0;
                for (; i < n && (uint)(s[i] - '0') <= 9; i++, expDigits++)
                {
                    if (e > 10000) return false;
                    e = e * 10 + (s[i] - '0');
                }
                if (expDigits == 0) return false;
                exponent += negativeExponent ? -e : e;
            }
            return ObjReader.FastValue(mantissa, exponent, negative, out value);
        }
    }
}
