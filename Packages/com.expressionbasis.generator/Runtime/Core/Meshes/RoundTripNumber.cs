using System;
using System.Globalization;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// A double as the OBJ writers print it: the shortest decimal that parses back to the same
    /// double (.NET's "R" since .NET Core 3.0), invariant culture, "-0" as "0", as ASCII.
    /// <para>
    /// Why hand-written: the ICT job prints about two million numbers, and .NET's formatter took
    /// 85–140 ns each (a general digit generator, then the format string's rules); no
    /// netstandard2.1 library promises .NET's exact text. The fast path is Ryu's shortest-digit
    /// search (Adams 2018) done with exact 128-bit integers instead of Ryu's tables, and only where
    /// the answer is unambiguous; everything else goes to the runtime's own "R":
    /// </para>
    /// <list type="bullet">
    /// <item>magnitudes from 2^-14 to 2^50, printed without an exponent (.NET's "R" prints
    /// fixed-point for 1e-4 ≤ |v| &lt; 1e15; below, above, and for 0, subnormals and non-finite
    /// values: the runtime);</item>
    /// <item>a double whose rounding interval is asymmetric (a power of two: the mantissa field 0);</item>
    /// <item>a double whose value or either interval end is an exact integer at the 17–18 digit
    /// scale (where ties and the inclusion of an end would decide the digits).</item>
    /// </list>
    /// Everything outside those cases has exactly one shortest digit string closest to the double,
    /// which is what both Ryu and .NET print; the tests compare the two on millions of doubles.
    /// </summary>
    public static class RoundTripNumber
    {
        /// <summary>At most this many chars ("-1.2345678901234567E-308" is 24).</summary>
        public const int MaxLength = 32;

        // 10^p as two 64-bit halves, p = 0..22 (the fast path's scales: 3..22).
        static readonly ulong[] Pow10Low = new ulong[23], Pow10High = new ulong[23];

        // "00".."99": two digits per table look-up.
        static readonly byte[] DigitPairs = new byte[200];

        static RoundTripNumber()
        {
            for (int k = 0; k < 100; k++) { DigitPairs[2 * k] = (byte)('0' + k / 10); DigitPairs[2 * k + 1] = (byte)('0' + k % 10); }
            ulong lo = 1, hi = 0;
            for (int p = 0; p < 23; p++)
            {
                Pow10Low[p] = lo;
                Pow10High[p] = hi;
                // × 10 in 128 bits: (hi:lo) × 8 + (hi:lo) × 2.
                ulong lo8 = lo << 3, hi8 = (hi << 3) | (lo >> 61);
                ulong lo2 = lo << 1, hi2 = (hi << 1) | (lo >> 63);
                lo = lo8 + lo2;
                hi = hi8 + hi2 + (lo < lo8 ? 1UL : 0UL);
            }
        }

        /// <summary>Writes <paramref name="value"/> at <paramref name="at"/> (needs
        /// <see cref="MaxLength"/> bytes free); returns the position after it.</summary>
        public static int Format(byte[] buffer, int at, double value)
        {
            if (value == 0) { buffer[at] = (byte)'0'; return at + 1; } // "-0" prints as "0"
            if (TryDigits(value, out ulong digits, out int length, out int scale))
                return at + WriteFixed(new Span<byte>(buffer, at, buffer.Length - at), value < 0, digits, length, scale);
            Span<char> chars = stackalloc char[MaxLength];
            if (value.TryFormat(chars, out int written, "R", CultureInfo.InvariantCulture))
            {
                for (int k = 0; k < written; k++) buffer[at + k] = (byte)chars[k];
                return at + written;
            }
            var text = value.ToString("R", CultureInfo.InvariantCulture);
            for (int k = 0; k < text.Length; k++) buffer[at + k] = (byte)text[k];
            return at + text.Length;
        }

        /// <summary>The same text as chars, for the text writer.</summary>
        public static int Format(char[] buffer, int at, double value)
        {
            if (value == 0) { buffer[at] = '0'; return at + 1; }
            if (!TryDigits(value, out ulong digits, out int length, out int scale))
            {
                var text = value.ToString("R", CultureInfo.InvariantCulture);
                text.CopyTo(0, buffer, at, text.Length);
                return at + text.Length;
            }
            Span<byte> bytes = stackalloc byte[MaxLength];
            int n = WriteFixed(bytes, value < 0, digits, length, scale);
            for (int k = 0; k < n; k++) buffer[at + k] = (char)bytes[k];
            return at + n;
        }

        /// <summary>The shortest round-trip digits of |value| (no trailing zeros) and its scale,
        /// the number of digits before the decimal point (|value| = 0.digits × 10^scale), where the
        /// fast path applies and the scale is one that "R" prints without an exponent (-3..15).</summary>
        public static bool TryDigits(double value, out ulong digits, out int scale) => TryDigits(value, out digits, out _, out scale);

        static bool TryDigits(double value, out ulong digits, out int length, out int scale)
        {
            digits = 0;
            length = 0;
            scale = 0;
            long bits = BitConverter.DoubleToInt64Bits(value);
            int biased = (int)((bits >> 52) & 0x7FF);
            ulong fraction = (ulong)bits & 0xFFFFFFFFFFFFFUL;
            int e = biased - 1023; // |value| in [2^e, 2^(e+1))
            if (e < -14 || e > 49 || fraction == 0) return false;
            ulong m = fraction | (1UL << 52);
            // Scale 10^p that puts |value| × 10^p in [1e17, 2e18): 10^d ≤ 2^e < 10^(d+1).
            int d = (e * 78913) >> 18; // floor(e log10 2), exact for |e| ≤ 1650 (Ryu's log10Pow2)
            int p = 17 - d;
            // The value and its rounding interval's ends, (2m, 2m ± 1) × 2^(e-53), times 10^p:
            // exact 128-bit products shifted right by s = 53 - e (4..67).
            int s = 53 - e;
            ulong tenLow = Pow10Low[p], tenHigh = Pow10High[p];
            ulong productHigh = MultiplyHigh(m, tenLow, out ulong productLow) + m * tenHigh;
            // V = 2 m 10^p, U = V + 10^p, L = V - 10^p (all below 2^128).
            ulong vLow = productLow << 1, vHigh = (productHigh << 1) | (productLow >> 63);
            ulong uLow = vLow + tenLow, uHigh = vHigh + tenHigh + (uLow < vLow ? 1UL : 0UL);
            ulong lLow = vLow - tenLow, lHigh = vHigh - tenHigh - (vLow < tenLow ? 1UL : 0UL);
            if (!ShiftInexact(vHigh, vLow, s, out ulong vr) ||
                !ShiftInexact(uHigh, uLow, s, out ulong vp) ||
                !ShiftInexact(lHigh, lLow, s, out ulong vm))
                return false;
            // Ryu's common case: drop digits while a shorter number stays strictly inside (vm, vp)
            // (the interval is at least 22 units wide, so at least one digit goes), rounding the
            // value's own digits to the nearest (no ties: the value is not an integer here).
            int removed = 0;
            bool roundUp = false;
            int initialLength = vr >= 1000000000000000000UL ? 19 : 18; // |value| 10^p is in [1e17, 2e18)
            // Two digits at a time first (Ryu's too): one division each instead of two.
            ulong vpDiv100 = vp / 100, vmDiv100 = vm / 100;
            if (vpDiv100 > vmDiv100)
            {
                ulong vrDiv100 = vr / 100;
                roundUp = vr - 100 * vrDiv100 >= 50;
                vr = vrDiv100;
                vp = vpDiv100;
                vm = vmDiv100;
                removed = 2;
            }
            ulong vpDiv10 = vp / 10, vmDiv10 = vm / 10;
            while (vpDiv10 > vmDiv10)
            {
                ulong vrDiv10 = vr / 10;
                roundUp = vr - 10 * vrDiv10 >= 5;
                vr = vrDiv10;
                vp = vpDiv10;
                vm = vmDiv10;
                vpDiv10 = vp / 10;
                vmDiv10 = vm / 10;
                removed++;
            }
            ulong output = vr + (vr == vm || roundUp ? 1UL : 0UL);
            length = initialLength - removed;
            if (output == Pow10Low[length]) length++; // 99..9 rounded up
            while (output % 10 == 0) { output /= 10; removed++; length--; }
            scale = length + removed - p;
            if (scale < -3 || scale > 15) return false;
            digits = output;
            return true;
        }

        /// <summary>"R"'s fixed-point text: [-]digits with the point after <paramref name="scale"/>
        /// digits, "0.000ddd" for a scale of 0 or less, trailing zeros for a scale past the digits.</summary>
        static int WriteFixed(Span<byte> buffer, bool negative, ulong digits, int length, int scale)
        {
            int at = 0;
            if (negative) buffer[at++] = (byte)'-';
            if (scale <= 0)
            {
                buffer[at++] = (byte)'0';
                buffer[at++] = (byte)'.';
                for (int k = 0; k < -scale; k++) buffer[at++] = (byte)'0';
                WriteDigits(buffer, at + length, digits, length);
                return at + length;
            }
            if (scale >= length)
            {
                WriteDigits(buffer, at + length, digits, length);
                at += length;
                for (int k = length; k < scale; k++) buffer[at++] = (byte)'0';
                return at;
            }
            // All digits one place to the right, then the whole part's (scale: 1 or 2 for a
            // coordinate) moved back before the point: no division by a variable power of ten.
            WriteDigits(buffer, at + 1 + length, digits, length);
            for (int k = 0; k < scale; k++) buffer[at + k] = buffer[at + 1 + k];
            buffer[at + scale] = (byte)'.';
            return at + 1 + length;
        }

        /// <summary>The last <paramref name="count"/> decimal digits of <paramref name="value"/>
        /// (leading zeros included), ending before <paramref name="end"/>: two at a time, and in
        /// 32 bits below 10^8 (each digit by itself was half the formatter's time).</summary>
        static void WriteDigits(Span<byte> buffer, int end, ulong value, int count)
        {
            var pairs = DigitPairs;
            int pos = end;
            while (count >= 8 && value >= 100000000)
            {
                ulong q = value / 100000000;
                uint chunk = (uint)(value - q * 100000000);
                value = q;
                for (int k = 0; k < 4; k++)
                {
                    uint pairQ = chunk / 100;
                    int pair = 2 * (int)(chunk - pairQ * 100);
                    chunk = pairQ;
                    buffer[--pos] = pairs[pair + 1];
                    buffer[--pos] = pairs[pair];
                }
                count -= 8;
            }
            uint rest = (uint)value; // below 10^8 here, or count < 8 (then only its last digits are asked for)
            if (value >= 100000000) rest = (uint)(value % 100000000);
            for (; count >= 2; count -= 2)
            {
                uint pairQ = rest / 100;
                int pair = 2 * (int)(rest - pairQ * 100);
                rest = pairQ;
                buffer[--pos] = pairs[pair + 1];
                buffer[--pos] = pairs[pair];
            }
            if (count == 1) buffer[--pos] = (byte)('0' + rest % 10);
        }

        /// <summary>(high:low) >> s for s in 4..67, and false where the bits shifted out are all
        /// zero (the quotient exact: a tie or an interval end that the fast path leaves alone).</summary>
        static bool ShiftInexact(ulong high, ulong low, int s, out ulong quotient)
        {
            if (s < 64)
            {
                quotient = (low >> s) | (high << (64 - s));
                return (low & ((1UL << s) - 1)) != 0;
            }
            int t = s - 64;
            quotient = high >> t;
            return low != 0 || (high & ((1UL << t) - 1)) != 0;
        }

        /// <summary>The high 64 bits of a × b (<paramref name="low"/>: the low ones), in 32-bit
        /// halves: netstandard2.1 has no Math.BigMul for 64-bit operands.</summary>
        static ulong MultiplyHigh(ulong a, ulong b, out ulong low)
        {
            ulong aLow = (uint)a, aHigh = a >> 32, bLow = (uint)b, bHigh = b >> 32;
            ulong ll = aLow * bLow, lh = aLow * bHigh, hl = aHigh * bLow, hh = aHigh * bHigh;
            ulong middle = (ll >> 32) + (uint)lh + (uint)hl;
            low = (middle << 32) | (uint)ll;
            return hh + (lh >> 32) + (hl >> 32) + (middle >> 32);
        }
    }
}
