using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    [TestFixture]
    public class ObjWriterTests
    {
        // A template in canonical form (numbers as "R" prints them, LF, normals already the ones
        // the geometry gives), so writing it back with its own positions must give the same text.
        const string Template =
            "# a template with everything a DCC tool writes\n" +
            "mtllib head.mtl\n" +
            "o Head\n" +
            "v 0 0 0\n" +
            "v 1 0 0\n" +
            "v 1 1 0\n" +
            "v 0 1 0\n" +
            "v 2 0 0\n" +
            "v 2 1 0\n" +
            "vt 0 0\n" +
            "vt 0.5 0\n" +
            "vt 0.5 1\n" +
            "vt 0 1\n" +
            "vt 1 0\n" +
            "vt 1 1\n" +
            "vn 0 0 1\n" +
            "\n" +
            "g skin\n" +
            "s 1\n" +
            "usemtl Skin\n" +
            "f 1/1/1 2/2/1 3/3/1 4/4/1\n" +
            "# second group\n" +
            "g other\n" +
            "s off\n" +
            "usemtl Other\n" +
            "f 2/2/1 5/5/1 6/6/1 3/3/1\n";

        /// <summary>The template without its normal (recomputed normals of absurd positions such
        /// as 1e308 are not what the bit-exactness of positions is about).</summary>
        static readonly string TemplateNoNormals =
            Template.Replace("vn 0 0 1\n", "").Replace("/1\n", "\n").Replace("/1 ", " ");

        [Test]
        public void WritingBackTheTemplatesOwnPositionsGivesTheSameText()
        {
            var m = ObjMesh.Parse(Template, "t.obj");
            Assert.That(MeshToString.Write(m, m.Positions), Is.EqualTo(Template));
        }

        [Test]
        public void WritingBackKeepsEveryNonGeometryLineInOrderAndQuadsStayQuads()
        {
            var m = ObjMesh.Parse(Template, "t.obj");
            var moved = m.Positions.Select(p => new Vec3(p.X * 3 + 0.25, p.Y - 7, p.Z + 0.5 * p.X)).ToArray();
            var text = MeshToString.Write(m, moved);

            var kept = new[] { "#", "mtllib", "o", "g", "s", "usemtl", "f", "vt" };
            var expected = Template.Split('\n').Where(l => kept.Any(k => l.StartsWith(k + " ") || l == k)).ToArray();
            var actual = text.Split('\n').Where(l => kept.Any(k => l.StartsWith(k + " ") || l == k)).ToArray();
            Assert.That(actual, Is.EqualTo(expected));
            Assert.That(text, Does.Contain("f 1/1/1 2/2/1 3/3/1 4/4/1\n"));
            Assert.That(text, Does.Contain("f 2/2/1 5/5/1 6/6/1 3/3/1\n"));

            var back = ObjMesh.Parse(text, "out.obj");
            Assert.That(back.FaceCount, Is.EqualTo(2));
            Assert.That(back.FaceStart, Is.EqualTo(new[] { 0, 4, 8 }));
            Assert.That(back.CornerTexCoord, Is.EqualTo(m.CornerTexCoord));
            Assert.That(back.TexCoords, Is.EqualTo(m.TexCoords));
            Assert.That(back.Materials, Is.EqualTo(new[] { "Skin", "Other" }));
            Assert.That(back.FaceMaterial, Is.EqualTo(m.FaceMaterial));
            Assert.That(back.Positions, Is.EqualTo(moved));
        }

        [Test]
        public void OutputUsesLfAndHasNoCarriageReturnsEvenForACrlfTemplate()
        {
            var m = ObjMesh.Parse(Template.Replace("\n", "\r\n"), "crlf.obj");
            var text = MeshToString.Write(m, m.Positions);
            Assert.That(text, Does.Not.Contain("\r"));
            Assert.That(text, Is.EqualTo(Template));
        }

        [Test]
        public void ExtraValuesAfterXyzAreWrittenBack()
        {
            var m = ObjMesh.Parse("v 1 2 3 0.5 0.25 0.125\nv 0 0 0\nv 0 1 0\nf 1 2 3\n", "c.obj");
            var text = MeshToString.Write(m, new[] { new Vec3(4, 5, 6), new Vec3(0, 0, 0), new Vec3(0, 1, 0) });
            Assert.That(text, Is.EqualTo("v 4 5 6 0.5 0.25 0.125\nv 0 0 0\nv 0 1 0\nf 1 2 3\n"));
        }

        [Test]
        public void WrongNumberOfPositionsIsRefused()
        {
            var m = ObjMesh.Parse(Template, "t.obj");
            Assert.Throws<ArgumentException>(() => MeshToString.Write(m, m.Positions.Take(5).ToArray()));
        }

        [Test]
        public void NormalsAreRecomputedFromTheNewPositions()
        {
            // The XY-plane template (normal +z) rotated 90 degrees about x: (x, y, z) -> (x, -z, y).
            // Its plane becomes y = 0 and the normal R (0, 0, 1) = (0, -1, 0).
            var m = ObjMesh.Parse(Template, "t.obj");
            var rotated = m.Positions.Select(p => 2.5 * new Vec3(p.X, -p.Z, p.Y)).ToArray();
            var text = MeshToString.Write(m, rotated);
            var back = ObjMesh.Parse(text, "rot.obj");
            Assert.That(back.Normals.Length, Is.EqualTo(1));
            var n = back.Normals[0];
            Assert.That(n.X, Is.EqualTo(0.0).Within(1e-15));
            Assert.That(n.Y, Is.EqualTo(-1.0).Within(1e-15));
            Assert.That(n.Z, Is.EqualTo(0.0).Within(1e-15));
        }

        [Test]
        public void WrongTemplateNormalsAreReplacedByTheGeometrysNormal()
        {
            // The template claims (1, 0, 0) for a plane tilted about x by 30 degrees.
            double c = Math.Cos(Math.PI / 6), s = Math.Sin(Math.PI / 6);
            var text = FormattableString.Invariant(
                $"v 0 0 0\nv 3 0 0\nv 3 {c:R} {s:R}\nv 0 {c:R} {s:R}\nvn 1 0 0\nf 1//1 2//1 3//1 4//1\n");
            var m = ObjMesh.Parse(text, "tilt.obj");
            var normals = MeshToString.RecomputeNormals(m, m.Positions);
            // (1, 0, 0) x (0, c, s) = (0, -s, c)
            Assert.That(normals[0].X, Is.EqualTo(0.0).Within(1e-15));
            Assert.That(normals[0].Y, Is.EqualTo(-s).Within(1e-15));
            Assert.That(normals[0].Z, Is.EqualTo(c).Within(1e-15));
            Assert.That(normals[0].Length, Is.EqualTo(1.0).Within(1e-15));
            var written = ObjMesh.Parse(MeshToString.Write(m, m.Positions), "w.obj").Normals[0];
            Assert.That(written, Is.EqualTo(normals[0]));
        }

        [Test]
        public void SharedNormalIndexAveragesAndSeparateIndicesStayHard()
        {
            // A fold along the x axis: face A in the plane z = 0 (normal +z), face B in the plane
            // y = 0, wound 1 6 5 2 consistently with A (it runs the shared edge 2-1 the other way),
            // so its normal is (0, 0, 1) x (1, 0, 1) = (0, 1, 0). Both have area 1, so a normal
            // index both faces share becomes the bisector (0, 1, 1) / sqrt 2.
            const string geometry =
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 0 1\nv 0 0 1\n";
            var smooth = ObjMesh.Parse(geometry + "vn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 1//1 6//1 5//1 2//1\n", "smooth.obj");
            var ns = MeshToString.RecomputeNormals(smooth, smooth.Positions);
            double h = Math.Sqrt(0.5);
            Assert.That(ns[0].X, Is.EqualTo(0.0).Within(1e-15));
            Assert.That(ns[0].Y, Is.EqualTo(h).Within(1e-15));
            Assert.That(ns[0].Z, Is.EqualTo(h).Within(1e-15));

            var hard = ObjMesh.Parse(geometry + "vn 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 1//2 6//2 5//2 2//2\n", "hard.obj");
            var nh = MeshToString.RecomputeNormals(hard, hard.Positions);
            Assert.That(nh[0], Is.EqualTo(new Vec3(0, 0, 1)));
            Assert.That(nh[1], Is.EqualTo(new Vec3(0, 1, 0)));
        }

        [Test]
        public void NormalsNoFaceUsesAreKeptAsTheTemplateHadThem()
        {
            var m = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0.6 0.8 0\nvn 0 0 1\nf 1//2 2//2 3//2\n", "u.obj");
            var n = MeshToString.RecomputeNormals(m, m.Positions);
            Assert.That(n[0], Is.EqualTo(new Vec3(0.6, 0.8, 0)));
            Assert.That(n[1], Is.EqualTo(new Vec3(0, 0, 1)));
        }

        [Test]
        public void ATemplateWithoutNormalsGetsNoNormals()
        {
            var m = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "n.obj");
            var text = MeshToString.Write(m, m.Positions.Select(p => p * 2).ToArray());
            Assert.That(text, Does.Not.Contain("vn"));
            Assert.That(ObjMesh.Parse(text, "n2.obj").Normals, Is.Empty);
        }

        static readonly double[] Awkward =
        {
            0.1 + 0.2, 1e-300, -123456.789e10, double.Epsilon, -double.Epsilon,
            double.MaxValue, double.MinValue, 1.0 / 3.0, -2.0 / 3.0, Math.PI, Math.E,
            2.2250738585072014E-308,   // smallest normal
            2.2250738585072009E-308,   // largest subnormal
            1e23, 5e-324, 9007199254740993.0, 0.30000000000000004, 123456789012345678.0,
            1.7976931348623157e308 / 3, 4.9406564584124654e-322, 1e-7, 1e21, 1e15 + 0.3,
        };

        [Test]
        public void AwkwardDoublesSurviveParseWriteParseBitForBit()
        {
            var m = ObjMesh.Parse(TemplateNoNormals, "t.obj");
            Assert.That(m.Normals, Is.Empty);
            Assert.That(m.FaceStart, Is.EqualTo(new[] { 0, 4, 8 }));
            var positions = new Vec3[m.VertexCount];
            // Cover every value in every coordinate slot over a few passes.
            for (int pass = 0; pass < Awkward.Length; pass++)
            {
                for (int i = 0; i < positions.Length; i++)
                    positions[i] = new Vec3(Awkward[(pass + 3 * i) % Awkward.Length], Awkward[(pass + 3 * i + 1) % Awkward.Length],
                                            Awkward[(pass + 3 * i + 2) % Awkward.Length]);
                AssertRoundTrips(m, positions);
            }
        }

        [Test]
        public void RandomBitPatternsSurviveParseWriteParseBitForBit()
        {
            var rng = new Random(20240611);
            var m = ObjMesh.Parse(TemplateNoNormals, "t.obj");
            var bytes = new byte[8];
            for (int pass = 0; pass < 300; pass++)
            {
                var positions = new Vec3[m.VertexCount];
                for (int i = 0; i < positions.Length; i++)
                {
                    var c = new double[3];
                    for (int j = 0; j < 3; j++)
                    {
                        do { rng.NextBytes(bytes); c[j] = BitConverter.ToDouble(bytes, 0); }
                        while (double.IsNaN(c[j]) || double.IsInfinity(c[j]) || c[j] == 0);
                    }
                    positions[i] = new Vec3(c[0], c[1], c[2]);
                }
                AssertRoundTrips(m, positions);
            }
        }

        [Test]
        public void AwkwardTexCoordsAndPositionsInTheFileSurviveAWriteUnchanged()
        {
            // Numbers as a file gives them (not in shortest form) parse to doubles that the writer
            // must print so that they parse back to the very same doubles.
            var text =
                "v 0.1000000000000000055511151231257827 -123456.789e10 1E-300\n" +
                "v 4.9406564584124654E-324 0.30000000000000004 +7.50\n" +
                "v 1.7976931348623157e308 -0.000001 12345678901234567890\n" +
                "vt 0.333333333333333333333 0.1\n" +
                "f 1/1 2/1 3/1\n";
            var m = ObjMesh.Parse(text, "a.obj");
            var back = ObjMesh.Parse(MeshToString.Write(m, m.Positions), "b.obj");
            for (int i = 0; i < m.VertexCount; i++)
                for (int j = 0; j < 3; j++)
                    ObjTestSupport.AssertSameBits(m.Positions[i][j], back.Positions[i][j], $"v{i}[{j}]");
            Assert.That(m.Positions[1].X, Is.EqualTo(double.Epsilon));
            Assert.That(m.Positions[0].Y, Is.EqualTo(-1.23456789e15));
            Assert.That(back.TexCoords, Is.EqualTo(m.TexCoords));
        }

        [Test]
        public void NegativeZeroIsWrittenAsZero()
        {
            var m = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "z.obj");
            var text = MeshToString.Write(m, new[] { new Vec3(-0.0, 0, -0.0), new Vec3(1, -0.0, 0), new Vec3(0, 1, 0) });
            Assert.That(text, Does.StartWith("v 0 0 0\nv 1 0 0\n"));
            Assert.That(MeshToString.FormatNumber(-0.0), Is.EqualTo("0"));
        }

        [Test]
        public void WriteIsIdempotent()
        {
            var m = ObjMesh.Parse(Template, "t.obj");
            var positions = m.Positions.Select((p, i) => new Vec3(p.X + 0.1 * i, p.Y / 3, p.Z - 1e-9 * i)).ToArray();
            var first = MeshToString.Write(m, positions);
            var again = ObjMesh.Parse(first, "first.obj");
            Assert.That(MeshToString.Write(again, again.Positions), Is.EqualTo(first));
        }

        [Test]
        public void MeshWithoutLayoutIsWrittenCanonicallyAndReadsBackTheSame()
        {
            var text =
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0.5 0\n" +
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
                "vn 0 0 1\n" +
                "usemtl A\n" +
                "f 1/1/1 2/2/1 3/3/1 4/4/1\n" +
                "usemtl B\n" +
                "f 2//1 5//1 6//1 3//1\n" +
                "f 5/1 7/2 6/3\n" +
                "usemtl A\n" +
                "f 1 2 4\n";
            var m = ObjMesh.Parse(text, "nl.obj", keepLayout: false);
            var moved = m.Positions.Select(p => new Vec3(p.X, p.Y, 0.1 + 0.2)).ToArray();
            var written = MeshToString.Write(m, moved);
            var back = ObjMesh.Parse(written, "back.obj");
            Assert.That(back.Positions, Is.EqualTo(moved));
            Assert.That(back.TexCoords, Is.EqualTo(m.TexCoords));
            Assert.That(back.FaceStart, Is.EqualTo(m.FaceStart));
            Assert.That(back.CornerPosition, Is.EqualTo(m.CornerPosition));
            Assert.That(back.CornerTexCoord, Is.EqualTo(m.CornerTexCoord));
            Assert.That(back.CornerNormal, Is.EqualTo(m.CornerNormal));
            Assert.That(back.FaceMaterial.Select(i => back.Materials[i]), Is.EqualTo(new[] { "A", "B", "B", "A" }));
            Assert.That(back.Normals.Length, Is.EqualTo(1));
            Assert.That(back.Normals[0], Is.EqualTo(new Vec3(0, 0, 1)));
        }

        [Test]
        public void MeshBuiltInCodeKeepsItsQuadsAndUvs()
        {
            var positions = new[] { new Vec3(0, 0, 0), new Vec3(1, 0, 0), new Vec3(1, 1, 0), new Vec3(0, 1, 0), new Vec3(0.5, 2, 0) };
            var faces = new List<int[]> { new[] { 0, 1, 2, 3 }, new[] { 3, 2, 4 } };
            var uv = new double[] { 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 1 };
            var faceUv = new List<int[]> { new[] { 0, 1, 2, 3 }, new[] { 3, 2, 4 } };
            var m = ObjMesh.FromFaces("code", positions, faces, uv, faceUv);
            Assert.That(m.TriangleCount, Is.EqualTo(3));
            var text = MeshToString.Write(m, positions);
            Assert.That(text, Does.Contain("f 1/1 2/2 3/3 4/4\n"));
            Assert.That(text, Does.Contain("f 4/4 3/3 5/5\n"));
            var back = ObjMesh.Parse(text, "code.obj");
            Assert.That(back.Positions, Is.EqualTo(positions));
            Assert.That(back.TexCoords, Is.EqualTo(uv));
            Assert.That(back.FaceStart, Is.EqualTo(new[] { 0, 4, 7 }));
            Assert.That(back.Triangles, Is.EqualTo(m.Triangles));
        }

        [TestCase("de-DE")]
        [TestCase("fr-FR")]
        [TestCase("ru-RU")]
        public void WritingUnderACommaCulturePrintsPointDecimals(string culture)
        {
            ObjTestSupport.WithCulture(culture, () =>
            {
                var m = ObjMesh.Parse(Template, "t.obj");
                var positions = m.Positions.Select(p => new Vec3(p.X + 0.5, -1234567.25 * (p.Y + 1), 1e-5)).ToArray();
                var text = MeshToString.Write(m, positions);
                Assert.That(text, Does.Not.Contain(","));
                Assert.That(text, Does.Contain("v 0.5 -1234567.25 1E-05\n"));
                Assert.That(text, Does.Not.Contain("\u00A0").And.Not.Contain("\u202F"));
                Assert.That(MeshToString.FormatNumber(0.1 + 0.2), Is.EqualTo("0.30000000000000004"));
                Assert.That(ObjMesh.Parse(text, "back.obj").Positions, Is.EqualTo(positions));
            });
        }

        [TestCase("de-DE")]
        [TestCase("fr-FR")]
        [TestCase("ru-RU")]
        public void ReadingUnderACommaCultureReadsPointDecimalsAndRejectsCommas(string culture)
        {
            ObjTestSupport.WithCulture(culture, () =>
            {
                var m = ObjMesh.Parse("v 1.5 -2.25 1e-3\nv 0 0 0\nv 0 1 0\nvt 0.75 0.5\nf 1/1 2/1 3/1\n", "dot.obj");
                Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1.5, -2.25, 0.001)));
                Assert.That(m.TexCoords, Is.EqualTo(new[] { 0.75, 0.5 }));
                // "1,5" is this culture's way of writing 1.5, but an OBJ file never uses it.
                ObjTestSupport.AssertFails("v 1,5 2 3\nv 0 0 0\nv 0 1 0\nf 1 2 3\n", "comma.obj", 1, "malformed number '1,5'");
            });
        }

        [TestCase("de-DE")]
        [TestCase("fr-FR")]
        [TestCase("ru-RU")]
        public void FileWrittenAndReadUnderACommaCultureRoundTrips(string culture)
        {
            using (var tmp = new TempFolder())
            {
                ObjTestSupport.WithCulture(culture, () =>
                {
                    var m = ObjMesh.Parse(TemplateNoNormals, "t.obj");
                    var positions = m.Positions.Select((p, i) => new Vec3(Awkward[i], -Awkward[i + 1], p.Y + 0.1)).ToArray();
                    var path = tmp.File("out.obj");
                    AtomicFile.WriteAllText(path, MeshToString.Write(m, positions));
                    var raw = System.IO.File.ReadAllText(path);
                    foreach (var line in raw.Split('\n').Where(l => l.StartsWith("v ") || l.StartsWith("vn ") || l.StartsWith("vt ")))
                        Assert.That(line, Does.Not.Contain(","), line);
                    // Parsed from the file's text: ObjMesh.Read would refuse these awkward doubles
                    // (up to ±double.MaxValue) as coordinates no solve can carry (CoordinateRange).
                    var back = ObjMesh.Parse(raw, path);
                    for (int i = 0; i < positions.Length; i++)
                        for (int j = 0; j < 3; j++)
                            ObjTestSupport.AssertSameBits(positions[i][j], back.Positions[i][j], $"v{i}[{j}] under {culture}");
                });
            }
        }

        [Test]
        public void ExtremePositionsNeverGiveNonFiniteNormals()
        {
            // Cross products of coordinates near 1e200 overflow, near 1e-200 underflow. The writer
            // must still write a file that its own reader accepts, with unit normals where the
            // direction is known.
            var m = ObjMesh.Parse(Template, "t.obj");
            foreach (double scale in new[] { 1e150, 1e200, 1e300, double.MaxValue / 4, 1e-140, 1e-170, 1e-200, 1e-300, double.Epsilon })
            {
                var positions = m.Positions.Select(p => scale * p).ToArray();
                var normals = MeshToString.RecomputeNormals(m, positions);
                Assert.That(normals[0].IsFinite, Is.True, $"scale {scale:R}: {normals[0]}");
                Assert.That(normals[0].Length, Is.EqualTo(1.0).Within(1e-12), $"scale {scale:R}");
                Assert.That(normals[0].Z, Is.EqualTo(1.0).Within(1e-12), $"scale {scale:R}");
                var back = ObjMesh.Parse(MeshToString.Write(m, positions), "extreme.obj");
                Assert.That(back.Positions, Is.EqualTo(positions));
            }
        }

        static void AssertRoundTrips(ObjMesh template, Vec3[] positions)
        {
            var text = MeshToString.Write(template, positions);
            var back = ObjMesh.Parse(text, "rt.obj");
            Assert.That(back.VertexCount, Is.EqualTo(positions.Length));
            for (int i = 0; i < positions.Length; i++)
                for (int j = 0; j < 3; j++)
                    ObjTestSupport.AssertSameBits(positions[i][j], back.Positions[i][j], $"v{i}[{j}]");
            // A second write of what was read gives the same text: nothing drifts.
            Assert.That(MeshToString.Write(back, back.Positions), Is.EqualTo(text));
        }
    }
}
