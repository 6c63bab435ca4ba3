using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>The byte writer that ObjFilesSink uses gives exactly the bytes of the text writer
    /// (MeshToString, encoded as AtomicFile encodes it): per number, and per whole file.</summary>
    public class ObjFileWriterTests
    {
        [Test]
        public void NumbersPrintAsTheTextWriterPrintsThem()
        {
            var values = new List<double>
            {
                0.0, -0.0, 1, -1, 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, Math.PI, -Math.E, 100, 1e14, 1e15, 1e16, 123456789012345.6,
                1234567890123456.7, 0.0001, 0.00001, 0.000123456789, 1e-5, 9.999999999999999e-5, 1e-300, 1e300,
                double.Epsilon, -double.Epsilon, 2.2250738585072014E-308, 2.2250738585072009E-308, double.MaxValue, double.MinValue,
                4.54747e-13, -2.48251, 11.8387, 9007199254740993, 9007199254740992, 4503599627370496.5, 5e-324, 1.7976931348623157E+308,
                0.1 + 0.2, 1 - 1e-16, 1 + 2.220446049250313e-16, 123456.789e3, 9.5, 0.5, 0.25, 1e21, 1e22, 1e23, 5e-7, 8.41e21,
            };
            for (int e = -320; e <= 308; e++) { values.Add(Math.Pow(10, e)); values.Add(Math.Pow(10, e) * 1.5); }
            for (int e = -1074; e <= 1023; e += 7) values.Add(Math.Pow(2, e));
            var random = new Random(20261215);
            var bits = new byte[8];
            for (int i = 0; i < 200000; i++)
            {
                random.NextBytes(bits);
                double d = BitConverter.ToDouble(bits, 0);
                if (!double.IsNaN(d) && !double.IsInfinity(d)) values.Add(d);
                values.Add((random.NextDouble() - 0.5) * 30);                      // head-sized coordinates
                values.Add(Math.Round((random.NextDouble() - 0.5) * 30, 6));      // as exporters write them
                values.Add((random.NextDouble() - 0.5) * Math.Pow(10, random.Next(-30, 30)));
            }
            var buffer = new byte[64];
            foreach (var v in values)
            {
                int n = RoundTripNumber.Format(buffer, 3, v) - 3;
                var text = Encoding.ASCII.GetString(buffer, 3, n);
                var reference = new StringBuilder();
                MeshToString.AppendNumber(reference, v, new char[64]);
                Assert.That(text, Is.EqualTo(reference.ToString()), "bits " + BitConverter.DoubleToInt64Bits(v).ToString("X16"));
                Assert.That(double.Parse(text, System.Globalization.CultureInfo.InvariantCulture), Is.EqualTo(v == 0 ? 0 : v), text);
            }
        }

        [Test]
        public void FilesAreByteForByteTheTextWritersOutput()
        {
            // Comments (one not UTF-8), extras after x y z, normals, CRLF and lone-CR line ends, groups, quads.
            var text = Encoding.UTF8.GetBytes("# \u00e9t\u00e9 caf\u00e9\r\nmtllib m.mtl\r\no thing\nv 0 0 0 1.0\nv 1 0 0\nv 1 1 0 0.5 0.5 0.5\r" +
                                              "v 0 1 0.5\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\ng group\nusemtl skin\ns 1\n" +
                                              "f 1/1/1 2/2/1 3/3/1 4/4/2\n# between \U0001F600 (a surrogate pair)\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\n");
            text[3] = 0xE9; // Latin-1 'é' in the comment: kept byte for byte
            using (var folder = new TempFolder())
            {
                var path = folder.File("t.obj");
                File.WriteAllBytes(path, text);
                var template = ObjMesh.Read(path, keepLayout: true);
                var moved = (Vec3[])template.Positions.Clone();
                moved[1] = new Vec3(1.0 / 3, -0.0, 1e-20);
                moved[3] = new Vec3(0, 1, 0.5000000000000001);
                AssertSameBytes(template, template.Positions);
                AssertSameBytes(template, moved);
            }
            // A mesh built in code (no layout): the canonical form.
            var built = Procedural.SourceNeutral();
            AssertSameBytes(built, Procedural.SourceShapes()[0]);
            // Its file read back: a template whose own lines have 17-digit numbers, as outputs do.
            var written = ObjMesh.Parse(MeshToString.Write(built, Procedural.Map(built.Positions, p => p * -1.0000000000000002e-7)), "written.obj");
            AssertSameBytes(written, written.Positions);
            AssertSameBytes(written, Procedural.SourceShapes()[1]);
        }

        [Test]
        public void IctFilesAreByteForByteTheTextWritersOutput()
        {
            var ict = SharedData.IctOrIgnore();
            var template = ObjMesh.Read(Path.Combine(ict, "identity003.obj"), keepLayout: true);
            var shape = ObjMesh.Read(Path.Combine(ict, "jawOpen.obj"), keepLayout: false).Positions;
            var mixed = (Vec3[])template.Positions.Clone();
            for (int i = 0; i < mixed.Length; i += 3) mixed[i] = shape[i] * 1.0000001;
            AssertSameBytes(template, mixed);
        }

        static void AssertSameBytes(ObjMesh template, IReadOnlyList<Vec3> positions)
        {
            var expected = RawUtf8.Encoding.GetBytes(MeshToString.Write(template, positions));
            // One thread, and several formatting the template's lines in blocks (joined in order).
            foreach (int threads in new[] { 1, 3 })
            {
                var stream = new MemoryStream();
                new ObjFileWriter(template, threads).Write(stream, positions);
                var actual = stream.ToArray();
                int first = 0;
                while (first < Math.Min(expected.Length, actual.Length) && expected[first] == actual[first]) first++;
                Assert.That(first, Is.EqualTo(Math.Max(expected.Length, actual.Length)),
                    $"{threads} threads: first difference at byte {first} of {expected.Length} (ours {actual.Length})");
            }
        }
    }
}
