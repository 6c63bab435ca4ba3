using System;
using System.Text;

namespace ExpressionBasis.IO
{
    /// <summary>
    /// UTF-8 that keeps the bytes which are not UTF-8. Decoding maps each such byte b (0x80–0xFF)
    /// to the lone low surrogate U+DC00 + b, a char that valid UTF-8 never decodes to (the
    /// "surrogateescape" of Python's file names); encoding maps those chars back to the byte and
    /// everything else to ordinary UTF-8 (any other lone surrogate to U+FFFD, as UTF-8 encoders do).
    /// So an OBJ comment, group or material name in Latin-1 or Shift-JIS comes back byte for byte
    /// from read → write (issue 7), while the file's numbers parse as before and a valid 'é' stays
    /// one char. Strings shown to people or written into other formats (glTF, Unity names) go
    /// through <see cref="Displayable"/>, which makes each kept byte U+FFFD, as a plain UTF-8
    /// reader would.
    /// </summary>
    public static class RawUtf8
    {
        /// <summary>The encoding; no byte-order mark.</summary>
        public static Encoding Encoding { get; } = new RawUtf8Encoding();

        /// <summary>True for the chars that stand for a byte that was not UTF-8.</summary>
        public static bool IsRawByte(char c) => c >= '\uDC80' && c <= '\uDCFF';

        public static bool ContainsRawBytes(ReadOnlySpan<char> s)
        {
            foreach (char c in s) if (IsRawByte(c)) return true;
            return false;
        }

        /// <summary><paramref name="s"/> with each kept byte replaced by U+FFFD: valid Unicode.</summary>
        public static string Displayable(string s)
        {
            if (s == null || !ContainsRawBytes(s.AsSpan())) return s;
            var chars = s.ToCharArray();
            for (int i = 0; i < chars.Length; i++) if (IsRawByte(chars[i])) chars[i] = '\uFFFD';
            return new string(chars);
        }

        /// <summary>
        /// Decodes <paramref name="count"/> bytes into <paramref name="chars"/> (replaced by a larger
        /// array when too small) and returns the number of chars. Valid UTF-8 (nearly every file)
        /// takes the runtime's fast decoder; only a file in which that decoder had to put U+FFFD is
        /// decoded again byte by byte.
        /// </summary>
        public static int Decode(byte[] bytes, int index, int count, ref char[] chars)
        {
            int n = Utf8.GetCharCount(bytes, index, count);
            if (chars == null || chars.Length < n) chars = new char[Math.Max(n, 1 << 16)];
            int written = Utf8.GetChars(bytes, index, count, chars, 0);
            if (new ReadOnlySpan<char>(chars, 0, written).IndexOf('\uFFFD') < 0) return written;
            if (chars.Length < count) chars = new char[count]; // at most one char per byte
            return DecodeKeepingBytes(new ReadOnlySpan<byte>(bytes, index, count), chars, false, out _);
        }

        static readonly Encoding Utf8 = new UTF8Encoding(false);

        /// <summary>
        /// Strict UTF-8 (the well-formed sequences of Unicode's table 3-7: no overlong forms, no
        /// encoded surrogates, nothing above U+10FFFF), each byte of anything else becoming
        /// U+DC00 + byte. Writes into <paramref name="chars"/> unless it is empty (then only counts).
        /// With <paramref name="stopBeforeIncomplete"/>, a sequence cut off by the end of the bytes is
        /// left unread (<paramref name="consumed"/> says where it starts) for a streaming decoder.
        /// </summary>
        static int DecodeKeepingBytes(ReadOnlySpan<byte> s, Span<char> chars, bool stopBeforeIncomplete, out int consumed)
        {
            bool count = chars.IsEmpty;
            int i = 0, o = 0, n = s.Length;
            while (i < n)
            {
                byte b = s[i];
                if (b < 0x80)
                {
                    if (!count) chars[o] = (char)b;
                    o++;
                    i++;
                    continue;
                }
                int need, cp;
                byte lo = 0x80, hi = 0xBF;
                if (b >= 0xC2 && b <= 0xDF) { need = 1; cp = b & 0x1F; }
                else if (b == 0xE0) { need = 2; cp = b & 0x0F; lo = 0xA0; }
                else if ((b >= 0xE1 && b <= 0xEC) || b == 0xEE || b == 0xEF) { need = 2; cp = b & 0x0F; }
                else if (b == 0xED) { need = 2; cp = b & 0x0F; hi = 0x9F; }
                else if (b == 0xF0) { need = 3; cp = b & 0x07; lo = 0x90; }
                else if (b >= 0xF1 && b <= 0xF3) { need = 3; cp = b & 0x07; }
                else if (b == 0xF4) { need = 3; cp = b & 0x07; hi = 0x8F; }
                else { need = 0; cp = -1; }
                int k = 1;
                if (cp >= 0)
                {
                    for (; k <= need && i + k < n; k++)
                    {
                        byte c = s[i + k];
                        if (c < (k == 1 ? lo : 0x80) || c > (k == 1 ? hi : 0xBF)) break;
                        cp = (cp << 6) | (c & 0x3F);
                    }
                    if (k > need)
                    {
                        if (cp >= 0x10000)
                        {
                            if (!count) { chars[o] = (char)(0xD7C0 + (cp >> 10)); chars[o + 1] = (char)(0xDC00 | (cp & 0x3FF)); }
                            o += 2;
                        }
                        else
                        {
                            if (!count) chars[o] = (char)cp;
                            o++;
                        }
                        i += need + 1;
                        continue;
                    }
                    if (stopBeforeIncomplete && i + k == n) break; // valid so far: may go on in the next block
                }
                if (!count) chars[o] = (char)(0xDC00 + b);
                o++;
                i++;
            }
            consumed = i;
            return o;
        }

        sealed class RawUtf8Encoding : Encoding
        {
            public override string WebName => "utf-8";
            public override string EncodingName => "UTF-8 (bytes that are not UTF-8 kept)";

            public override int GetByteCount(char[] chars, int index, int count)
            {
                char pending = '\0';
                return Encode(new ReadOnlySpan<char>(chars, index, count), default, true, ref pending, true);
            }

            public override int GetBytes(char[] chars, int charIndex, int charCount, byte[] bytes, int byteIndex)
            {
                char pending = '\0';
                return Encode(new ReadOnlySpan<char>(chars, charIndex, charCount), new Span<byte>(bytes, byteIndex, bytes.Length - byteIndex), false, ref pending, true);
            }

            public override int GetCharCount(byte[] bytes, int index, int count) =>
                DecodeKeepingBytes(new ReadOnlySpan<byte>(bytes, index, count), default, false, out _);

            public override int GetChars(byte[] bytes, int byteIndex, int byteCount, char[] chars, int charIndex)
            {
                var source = new ReadOnlySpan<byte>(bytes, byteIndex, byteCount);
                int needed = DecodeKeepingBytes(source, default, false, out _);
                if (chars.Length - charIndex < needed) throw new ArgumentException("the char array is too small", nameof(chars));
                return needed == 0 ? 0 : DecodeKeepingBytes(source, new Span<char>(chars, charIndex, needed), false, out _);
            }

            public override string GetString(byte[] bytes, int index, int count)
            {
                var chars = new char[DecodeKeepingBytes(new ReadOnlySpan<byte>(bytes, index, count), default, false, out _)];
                if (chars.Length > 0) DecodeKeepingBytes(new ReadOnlySpan<byte>(bytes, index, count), chars, false, out _);
                return new string(chars);
            }

            public override int GetMaxByteCount(int charCount) => checked((charCount + 1) * 3);
            public override int GetMaxCharCount(int byteCount) => checked(byteCount + 1);
            public override Decoder GetDecoder() => new RawUtf8Decoder();
            public override Encoder GetEncoder() => new RawUtf8Encoder();

            /// <summary>Encodes (or, with <paramref name="count"/>, measures) <paramref name="chars"/>;
            /// <paramref name="pendingHigh"/> carries a high surrogate that ended the previous block.</summary>
            internal static int Encode(ReadOnlySpan<char> chars, Span<byte> bytes, bool count, ref char pendingHigh, bool flush)
            {
                int n = 0, i = 0;
                if (pendingHigh != '\0')
                {
                    if (chars.Length == 0)
                    {
                        if (flush) { n += Replacement(bytes, n, count); pendingHigh = '\0'; }
                        return n;
                    }
                    if (char.IsLowSurrogate(chars[0]))
                    {
                        Span<char> pair = stackalloc char[2];
                        pair[0] = pendingHigh;
                        pair[1] = chars[0];
                        n += count ? 4 : Utf8.GetBytes(pair, bytes.Slice(n));
                        i = 1;
                    }
                    else n += Replacement(bytes, n, count);
                    pendingHigh = '\0';
                }
                while (i < chars.Length)
                {
                    int start = i;
                    while (i < chars.Length && !char.IsSurrogate(chars[i])) i++;
                    if (i > start)
                    {
                        var run = chars.Slice(start, i - start);
                        n += count ? Utf8.GetByteCount(run) : Utf8.GetBytes(run, bytes.Slice(n));
                    }
                    if (i == chars.Length) break;
                    char c = chars[i];
                    if (char.IsHighSurrogate(c))
                    {
                        if (i + 1 < chars.Length)
                        {
                            if (char.IsLowSurrogate(chars[i + 1]))
                            {
                                n += count ? 4 : Utf8.GetBytes(chars.Slice(i, 2), bytes.Slice(n));
                                i += 2;
                            }
                            else { n += Replacement(bytes, n, count); i++; }
                        }
                        else
                        {
                            if (flush) n += Replacement(bytes, n, count);
                            else pendingHigh = c;
                            i++;
                        }
                    }
                    else
                    {
                        if (IsRawByte(c))
                        {
                            if (!count) bytes[n] = (byte)(c - 0xDC00);
                            n++;
                        }
                        else n += Replacement(bytes, n, count);
                        i++;
                    }
                }
                return n;
            }

            static int Replacement(Span<byte> bytes, int at, bool count)
            {
                if (!count) { bytes[at] = 0xEF; bytes[at + 1] = 0xBF; bytes[at + 2] = 0xBD; }
                return 3;
            }
        }

        /// <summary>Keeps a surrogate pair split across two blocks of a stream together.</summary>
        sealed class RawUtf8Encoder : Encoder
        {
            char _pending;

            public override int GetByteCount(char[] chars, int index, int count, bool flush)
            {
                char pending = _pending;
                return RawUtf8Encoding.Encode(new ReadOnlySpan<char>(chars, index, count), default, true, ref pending, flush);
            }

            public override int GetBytes(char[] chars, int charIndex, int charCount, byte[] bytes, int byteIndex, bool flush) =>
                RawUtf8Encoding.Encode(new ReadOnlySpan<char>(chars, charIndex, charCount), new Span<byte>(bytes, byteIndex, bytes.Length - byteIndex), false, ref _pending, flush);

            public override int GetByteCount(ReadOnlySpan<char> chars, bool flush)
            {
                char pending = _pending;
                return RawUtf8Encoding.Encode(chars, default, true, ref pending, flush);
            }

            public override int GetBytes(ReadOnlySpan<char> chars, Span<byte> bytes, bool flush) =>
                RawUtf8Encoding.Encode(chars, bytes, false, ref _pending, flush);

            public override void Reset() => _pending = '\0';
        }

        /// <summary>Keeps a sequence split across two blocks of a stream together.</summary>
        sealed class RawUtf8Decoder : Decoder
        {
            readonly byte[] _pending = new byte[3];
            int _pendingCount;

            byte[] Joined(byte[] bytes, int index, int count)
            {
                var all = new byte[_pendingCount + count];
                Array.Copy(_pending, all, _pendingCount);
                Array.Copy(bytes, index, all, _pendingCount, count);
                return all;
            }

            public override int GetCharCount(byte[] bytes, int index, int count) => GetCharCount(bytes, index, count, false);

            public override int GetCharCount(byte[] bytes, int index, int count, bool flush) =>
                DecodeKeepingBytes(Joined(bytes, index, count), default, !flush, out _);

            public override int GetChars(byte[] bytes, int byteIndex, int byteCount, char[] chars, int charIndex) =>
                GetChars(bytes, byteIndex, byteCount, chars, charIndex, false);

            public override int GetChars(byte[] bytes, int byteIndex, int byteCount, char[] chars, int charIndex, bool flush)
            {
                var all = Joined(bytes, byteIndex, byteCount);
                int needed = DecodeKeepingBytes(all, default, !flush, out int consumed);
                if (chars.Length - charIndex < needed) throw new ArgumentException("the char array is too small", nameof(chars));
                if (needed > 0) DecodeKeepingBytes(all, new Span<char>(chars, charIndex, needed), !flush, out consumed);
                _pendingCount = all.Length - consumed;
                Array.Copy(all, consumed, _pending, 0, _pendingCount);
                return needed;
            }

            public override void Reset() => _pendingCount = 0;
        }
    }
}
