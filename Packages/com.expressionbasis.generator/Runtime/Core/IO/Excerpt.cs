using System;
using System.Globalization;
using System.Text;

namespace ExpressionBasis.IO
{
    /// <summary>
    /// What an error message quotes of a token from a file: at most <see cref="MaxLength"/>
    /// characters, then "… (N characters)". A file can hold a 200 MB "number"; echoed whole, the
    /// message alone took 200–400 MB on stderr and gigabytes of memory (issue 7). Bytes that were
    /// not UTF-8 (<see cref="RawUtf8"/>) show as \xHH and control characters as \uHHHH, so a
    /// message is always one printable line.
    /// </summary>
    public static class Excerpt
    {
        public const int MaxLength = 80;

        public static string Of(string text) => text == null ? "null" : Of(text.AsSpan());

        public static string Of(ReadOnlySpan<char> text)
        {
            int keep = Math.Min(text.Length, MaxLength);
            // Never cut a surrogate pair in half.
            if (keep < text.Length && keep > 0 && char.IsHighSurrogate(text[keep - 1])) keep--;
            var sb = new StringBuilder(keep + 32);
            for (int i = 0; i < keep; i++)
            {
                char c = text[i];
                if (RawUtf8.IsRawByte(c)) sb.Append("\\x").Append(((int)c - 0xDC00).ToString("X2", CultureInfo.InvariantCulture));
                else if (c < 0x20 || c == 0x7F || (char.IsSurrogate(c) && !IsPaired(text, i)))
                    sb.Append("\\u").Append(((int)c).ToString("X4", CultureInfo.InvariantCulture));
                else sb.Append(c);
            }
            if (keep < text.Length)
                sb.Append("… (").Append(text.Length.ToString(CultureInfo.InvariantCulture)).Append(" characters)");
            return sb.ToString();
        }

        static bool IsPaired(ReadOnlySpan<char> s, int i) =>
            char.IsHighSurrogate(s[i]) ? i + 1 < s.Length && char.IsLowSurrogate(s[i + 1])
                                       : i > 0 && char.IsHighSurrogate(s[i - 1]);
    }
}
