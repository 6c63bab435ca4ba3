using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>The writers' own number formatter prints what .NET's "R" prints (the shortest
    /// round-trip text), on its fast path and off it.</summary>
    public class RoundTripNumberTests
    {
        /// <summary>.NET Core 3.0 and later print the shortest round-trip text for "R"; older
        /// runtimes printed 15 digits, else 17 (1/3 as 0.33333333333333331).</summary>
        static bool RuntimePrintsShortest => (1.0 / 3).ToString("R", CultureInfo.InvariantCulture) == "0.3333333333333333";

        static IEnumerable<double> Values()
        {
            var values = new List<double>
            {
                1, -1, 0.1, 0.3, 1.0 / 3, Math.PI, -Math.E, 100, 1e14, 1e15, 123456789012345.6, 999999999999999.9,
                0.0001, 0.00010000000000000002, 9.999999999999999e-5, 0.001, 0.000123456789, 1e-5, 5e-324,
                2.2250738585072014E-308, double.MaxValue, 4503599627370495.5, 1125899906842623.9, 0.1 + 0.2, 1 - 1e-16,
                9.5, 0.5, 0.75, 1.5, 1e16, 4.54747e-13, -2.48251, 11.8387, 6.103515625e-05, 6.1035156250000014e-05,
            };
            for (int e = -8; e <= 17; e++)
            {
                double t = Math.Pow(10, e);
                for (int k = 0; k < 4; k++) { values.Add(t); values.Add(-t); t = BitIncrement(t); }
                t = Math.Pow(10, e);
                for (int k = 0; k < 4; k++) { t = BitDecrement(t); values.Add(t); }
            }
            for (int e = -20; e <= 55; e++) { double t = Math.Pow(2, e); values.Add(t); values.Add(BitIncrement(t)); values.Add(BitDecrement(t)); }
            var random = new Random(20261215);
            var bits = new byte[8];
            for (int i = 0; i < 100000; i++)
            {
                random.NextBytes(bits);
                double d = BitConverter.ToDouble(bits, 0);
                if (!double.IsNaN(d) && !double.IsInfinity(d)) values.Add(d);
                values.Add((random.NextDouble() - 0.5) * 30);                                     // head-sized coordinates
                double rounded = Math.Round((random.NextDouble() - 0.5) * 30, random.Next(0, 9)); // as exporters write them
                values.Add(rounded);
                values.Add(BitIncrement(rounded));
                values.Add(BitDecrement(rounded));
                values.Add(random.Next(-1000000, 1000000) * Math.Pow(10, random.Next(-10, 12)));
                values.Add((random.NextDouble() - 0.5) * Math.Pow(10, random.Next(-6, 17)));
                values.Add(random.Next() * Math.Pow(2, random.Next(-60, 20)));                  // few binary digits
            }
            return values;
        }

        static double BitIncrement(double d) => BitConverter.Int64BitsToDouble(BitConverter.DoubleToInt64Bits(d) + (d >= 0 ? 1 : -1));
        static double BitDecrement(double d) => BitConverter.Int64BitsToDouble(BitConverter.DoubleToInt64Bits(d) - (d > 0 ? 1 : -1));

        [Test]
        public void PrintsWhatTheRuntimesShortestRoundTripPrints()
        {
            var bytes = new byte[64];
            var chars = new char[64];
            bool shortest = RuntimePrintsShortest;
            int fast = 0, count = 0;
            foreach (double v in Values())
            {
                count++;
                if (RoundTripNumber.TryDigits(v, out _, out _)) fast++;
                var text = Encoding.ASCII.GetString(bytes, 5, RoundTripNumber.Format(bytes, 5, v) - 5);
                var runtime = (v == 0 ? 0 : v).ToString("R", CultureInfo.InvariantCulture);
                var label = "bits " + BitConverter.DoubleToInt64Bits(v).ToString("X16");
                Assert.That(new string(chars, 2, RoundTripNumber.Format(chars, 2, v) - 2), Is.EqualTo(text), label + ": chars and bytes alike");
                Assert.That(double.Parse(text, CultureInfo.InvariantCulture), Is.EqualTo(v), label + " " + text);
                if (shortest) Assert.That(text, Is.EqualTo(runtime), label);
                else Assert.That(text.Length, Is.LessThanOrEqualTo(runtime.Length), label + " " + text);
            }
            // Most of these take the fast path (or the test would compare the runtime with itself).
            Assert.That(fast, Is.GreaterThan(count / 2), $"{fast} of {count} on the fast path");
        }

        [Test]
        public void ZeroAndNegativeZeroPrintAsZero()
        {
            var bytes = new byte[64];
            Assert.That(RoundTripNumber.Format(bytes, 0, -0.0), Is.EqualTo(1));
            Assert.That((char)bytes[0], Is.EqualTo('0'));
            Assert.That(MeshToString.FormatNumber(-0.0), Is.EqualTo("0"));
        }

        [Test]
        public void FastPathCoversHeadCoordinatesAndLeavesExponentsToTheRuntime()
        {
            Assert.That(RoundTripNumber.TryDigits(-2.4825100000000001, out ulong digits, out int scale), Is.True);
            Assert.That(digits, Is.EqualTo(248251UL));
            Assert.That(scale, Is.EqualTo(1));
            Assert.That(RoundTripNumber.TryDigits(1e-5, out _, out _), Is.False, "1E-05 is printed with an exponent");
            Assert.That(RoundTripNumber.TryDigits(0.5, out _, out _), Is.False, "a power of two: asymmetric interval");
            Assert.That(MeshToString.FormatNumber(1e-5), Is.EqualTo("1E-05"));
            Assert.That(MeshToString.FormatNumber(0.00012), Is.EqualTo("0.00012"));
            Assert.That(MeshToString.FormatNumber(123456789012345.6), Is.EqualTo("123456789012345.6"));
        }
    }
}
