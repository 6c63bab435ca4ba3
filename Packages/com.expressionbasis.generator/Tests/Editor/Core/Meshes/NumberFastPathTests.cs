using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>
    /// Both readers take most numbers by Clinger's fast path (an integer of at most 16 digits up
    /// to 2^53, and a power of ten within 10^±22) and the rest by double.Parse; every number must
    /// read as double.Parse reads it, bit for bit: 16- and 17-digit round-trip forms (what our
    /// writer prints), numbers at 2^53 and just past it, at 10^±22 and just past them, and random
    /// decimals of every length, on the text path (Parse) and on the byte path (a file read
    /// without its layout).
    /// </summary>
    public class NumberFastPathTests
    {
        static IEnumerable<string> Numbers()
        {
            yield return "9007199254740992";   // 2^53: fast
            yield return "9007199254740993";   // 2^53 + 1: past it, to double.Parse
            yield return "9007199254740991";
            yield return "9999999999999999";
            yield return "1000000000000000";
            yield return "0.9007199254740993";
            yield return "-9.007199254740993e5";
            yield return "1234567890123456e22";
            yield return "1234567890123456e23";
            yield return "1234567890123456e-22";
            yield return "1234567890123456e-23";
            yield return "0.000000000000000000001234567890123456";
            yield return "12345678901234567";
            yield return "0.1";
            yield return "-0";
            yield return "2.2250738585072014e-8";
            var random = new Random(20261215);
            for (int i = 0; i < 4000; i++)
            {
                // Shortest round-trip forms of random doubles (16 or 17 digits mostly), as written.
                double d = (random.NextDouble() - 0.5) * Math.Pow(10, random.Next(-9, 10));
                yield return d.ToString("R", CultureInfo.InvariantCulture);
                // Random decimals of 1 to 18 digits, a point anywhere, an exponent or none.
                var sb = new StringBuilder();
                if (random.Next(2) == 0) sb.Append('-');
                int digits = 1 + random.Next(18), point = random.Next(digits + 1);
                for (int k = 0; k < digits; k++)
                {
                    if (k == point && k > 0) sb.Append('.');
                    sb.Append((char)('0' + (k == 0 ? 1 + random.Next(9) : random.Next(10))));
                }
                if (random.Next(2) == 0) sb.Append('e').Append(random.Next(-25, 8));
                yield return sb.ToString();
            }
        }

        [Test]
        public void EveryNumberReadsAsDoubleParseReadsIt()
        {
            var numbers = new List<string>(Numbers());
            var text = new StringBuilder();
            // One vertex per number (x), two more so that the faces have a sane median edge.
            foreach (var n in numbers) text.Append("v ").Append(n).Append(" 0 0\n");
            text.Append("v 0 1e30 0\nv 0 0 1e30\n"); // edges of 1e30: every number here passes the coordinate check
            int a = numbers.Count + 1, b = numbers.Count + 2;
            for (int i = 1; i <= numbers.Count; i++) text.Append($"f {i} {a} {b}\n");
            var parsed = ObjMesh.Parse(text.ToString(), "numbers.obj", keepLayout: false);
            Geometry.Vec3[] fromFile;
            using (var folder = new TempFolder())
            {
                var path = folder.File("numbers.obj");
                File.WriteAllText(path, text.ToString());
                fromFile = ObjMesh.ReadPositions(path);
            }
            for (int i = 0; i < numbers.Count; i++)
            {
                long expected = BitConverter.DoubleToInt64Bits(double.Parse(numbers[i], NumberStyles.Float, CultureInfo.InvariantCulture));
                Assert.That(BitConverter.DoubleToInt64Bits(parsed.Positions[i].X), Is.EqualTo(expected), "text path: " + numbers[i]);
                Assert.That(BitConverter.DoubleToInt64Bits(fromFile[i].X), Is.EqualTo(expected), "byte path: " + numbers[i]);
            }
        }
    }
}
