using System;
using System.Linq;
using System.Text;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    [TestFixture]
    public class ObjReaderTests
    {
        const string Square =
            "v 0 0 0\n" +
            "v 1 0 0\n" +
            "v 1 1 0\n" +
            "v 0 1 0\n";

        const string SquareUvNormals =
            Square +
            "vt 0 0\n" +
            "vt 1 0\n" +
            "vt 1 1\n" +
            "vt 0 1\n" +
            "vn 0 0 1\n" +
            "vn 0 0 -1\n";

        [Test]
        public void PositionsAreReadInOrder()
        {
            var m = ObjMesh.Parse("v 1.5 -2.25 3e2\nv -0.125 .5 7.\nv 0 0 1\nf 1 2 3\n", "p.obj");
            Assert.That(m.VertexCount, Is.EqualTo(3));
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1.5, -2.25, 300)));
            Assert.That(m.Positions[1], Is.EqualTo(new Vec3(-0.125, 0.5, 7)));
            Assert.That(m.Positions[2], Is.EqualTo(new Vec3(0, 0, 1)));
            Assert.That(m.Name, Is.EqualTo("p.obj"));
        }

        [Test]
        public void IndexFormVertexOnly()
        {
            var m = ObjMesh.Parse(SquareUvNormals + "f 1 2 3\nf 1 3 4\n", "a.obj");
            Assert.That(m.FaceCount, Is.EqualTo(2));
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2, 0, 2, 3 }));
            Assert.That(m.CornerTexCoord, Is.All.EqualTo(-1));
            Assert.That(m.CornerNormal, Is.All.EqualTo(-1));
        }

        [Test]
        public void IndexFormVertexTexCoord()
        {
            var m = ObjMesh.Parse(SquareUvNormals + "f 1/4 2/3 3/2\n", "a.obj");
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2 }));
            Assert.That(m.CornerTexCoord, Is.EqualTo(new[] { 3, 2, 1 }));
            Assert.That(m.CornerNormal, Is.All.EqualTo(-1));
            Assert.That(m.TexCoords, Is.EqualTo(new double[] { 0, 0, 1, 0, 1, 1, 0, 1 }));
        }

        [Test]
        public void IndexFormVertexNormal()
        {
            var m = ObjMesh.Parse(SquareUvNormals + "f 1//2 2//1 3//2\n", "a.obj");
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2 }));
            Assert.That(m.CornerTexCoord, Is.All.EqualTo(-1));
            Assert.That(m.CornerNormal, Is.EqualTo(new[] { 1, 0, 1 }));
            Assert.That(m.Normals, Is.EqualTo(new[] { new Vec3(0, 0, 1), new Vec3(0, 0, -1) }));
        }

        [Test]
        public void IndexFormVertexTexCoordNormal()
        {
            var m = ObjMesh.Parse(SquareUvNormals + "f 4/1/2 3/2/1 2/3/2 1/4/1\n", "a.obj");
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 3, 2, 1, 0 }));
            Assert.That(m.CornerTexCoord, Is.EqualTo(new[] { 0, 1, 2, 3 }));
            Assert.That(m.CornerNormal, Is.EqualTo(new[] { 1, 0, 1, 0 }));
        }

        [Test]
        public void NegativeIndicesCountBackFromTheLastDefinedElement()
        {
            // The second batch of -3 -2 -1 must resolve against the 6 vertices defined by then.
            var text =
                "v 0 0 0\nv 1 0 0\nv 0 1 0\n" +
                "vt 0 0\nvt 1 0\nvt 0 1\n" +
                "vn 0 0 1\n" +
                "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n" +
                "v 0 0 1\nv 1 0 1\nv 0 1 1\n" +
                "vt 0.5 0.5\n" +
                "vn 0 1 0\n" +
                "f -3/-1/-1 -2/-1/-1 -1/-1/-1\n" +
                "f -6 -5 -4\n" +
                "f 1 -1 -2\n";
            var m = ObjMesh.Parse(text, "neg.obj");
            Assert.That(m.FaceCount, Is.EqualTo(4));
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2, 3, 4, 5, 0, 1, 2, 0, 5, 4 }));
            Assert.That(m.CornerTexCoord.Take(6).ToArray(), Is.EqualTo(new[] { 0, 1, 2, 3, 3, 3 }));
            Assert.That(m.CornerNormal.Take(6).ToArray(), Is.EqualTo(new[] { 0, 0, 0, 1, 1, 1 }));
        }

        [Test]
        public void NegativeAndPositiveIndicesGiveTheSameMesh()
        {
            var positive = ObjMesh.Parse(SquareUvNormals + "f 1/1/1 2/2/1 3/3/1 4/4/1\n", "p.obj");
            var negative = ObjMesh.Parse(SquareUvNormals + "f -4/-4/-2 -3/-3/-2 -2/-2/-2 -1/-1/-2\n", "n.obj");
            Assert.That(negative.CornerPosition, Is.EqualTo(positive.CornerPosition));
            Assert.That(negative.CornerTexCoord, Is.EqualTo(positive.CornerTexCoord));
            Assert.That(negative.CornerNormal, Is.EqualTo(positive.CornerNormal));
            Assert.That(negative.Triangles, Is.EqualTo(positive.Triangles));
        }

        [Test]
        public void QuadIsKeptAsOneFaceAndSplitIntoTwoTriangles()
        {
            var m = ObjMesh.Parse(Square + "f 1 2 3 4\n", "quad.obj");
            Assert.That(m.FaceCount, Is.EqualTo(1));
            Assert.That(m.FaceStart, Is.EqualTo(new[] { 0, 4 }));
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2, 3 }));
            Assert.That(m.TriangleCount, Is.EqualTo(2));
            Assert.That(m.Triangles, Is.EqualTo(new[] { 0, 1, 2, 0, 2, 3 }));
            Assert.That(m.TriangleFace, Is.EqualTo(new[] { 0, 0 }));
            // Both triangles keep the quad's orientation (+z) and together cover its unit area.
            double area = 0;
            for (int t = 0; t < m.TriangleCount; t++)
            {
                var n = TriangleAreaVector(m, t);
                Assert.That(n.Z, Is.GreaterThan(0));
                area += n.Length;
            }
            Assert.That(area, Is.EqualTo(1.0).Within(1e-15));
        }

        [TestCase(5)]
        [TestCase(6)]
        [TestCase(12)]
        public void NGonIsKeptAsOneFaceAndFannedIntoNMinusTwoTriangles(int n)
        {
            var sb = new StringBuilder();
            for (int i = 0; i < n; i++)
            {
                double a = 2 * Math.PI * i / n;
                sb.Append(FormattableString.Invariant($"v {Math.Cos(a):R} {Math.Sin(a):R} 0\n"));
            }
            sb.Append('f');
            for (int i = 1; i <= n; i++) sb.Append(' ').Append(i);
            sb.Append('\n');
            var m = ObjMesh.Parse(sb.ToString(), "ngon.obj");

            Assert.That(m.FaceCount, Is.EqualTo(1));
            Assert.That(m.FaceStart, Is.EqualTo(new[] { 0, n }));
            Assert.That(m.TriangleCount, Is.EqualTo(n - 2));
            Assert.That(m.TriangleFace, Is.All.EqualTo(0));
            double area = 0;
            for (int t = 0; t < m.TriangleCount; t++)
            {
                // A fan from the first corner: (0, t + 1, t + 2).
                Assert.That(m.Triangles[3 * t], Is.EqualTo(0));
                Assert.That(m.Triangles[3 * t + 1], Is.EqualTo(t + 1));
                Assert.That(m.Triangles[3 * t + 2], Is.EqualTo(t + 2));
                var v = TriangleAreaVector(m, t);
                Assert.That(v.Z, Is.GreaterThan(0));
                area += v.Length;
            }
            // The triangles tile the regular n-gon inscribed in the unit circle.
            double expected = 0.5 * n * Math.Sin(2 * Math.PI / n);
            Assert.That(area, Is.EqualTo(expected).Within(1e-12));
        }

        [Test]
        public void MixedTrianglesQuadsAndPentagonsMapTrianglesToTheirFaces()
        {
            var text =
                "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 1.5 2 0\n" +
                "f 1 2 5\n" +        // triangle
                "f 2 3 6 5\n" +      // quad
                "f 1 5 6 7 4\n";     // pentagon
            var m = ObjMesh.Parse(text, "mixed.obj");
            Assert.That(m.FaceCount, Is.EqualTo(3));
            Assert.That(m.FaceStart, Is.EqualTo(new[] { 0, 3, 7, 12 }));
            Assert.That(m.TriangleCount, Is.EqualTo(1 + 2 + 3));
            Assert.That(m.TriangleFace, Is.EqualTo(new[] { 0, 1, 1, 2, 2, 2 }));
            Assert.That(m.Triangles, Is.EqualTo(new[]
            {
                0, 1, 4,
                1, 2, 5, 1, 5, 4,
                0, 4, 5, 0, 5, 6, 0, 6, 3,
            }));
            Assert.That(m.FaceLine, Is.EqualTo(new[] { 8, 9, 10 }));
        }

        [Test]
        public void UvSeamsDoNotSplitVertices()
        {
            // Two quads share the edge 2-3 (positions), but each quad has its own UVs there: a seam.
            var text =
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n" +
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
                "f 1/1 2/2 3/3 4/4\n" +
                "f 2/5 5/6 6/7 3/8\n";
            var m = ObjMesh.Parse(text, "seam.obj");
            Assert.That(m.VertexCount, Is.EqualTo(6));
            Assert.That(m.Positions.Length, Is.EqualTo(6));
            Assert.That(m.TexCoords.Length / 2, Is.EqualTo(8));
            // The shared corners refer to the same positions but to different UVs.
            Assert.That(m.CornerPosition[1], Is.EqualTo(m.CornerPosition[4]));
            Assert.That(m.CornerPosition[2], Is.EqualTo(m.CornerPosition[7]));
            Assert.That(m.CornerTexCoord[1], Is.Not.EqualTo(m.CornerTexCoord[4]));
            Assert.That(m.CornerTexCoord[2], Is.Not.EqualTo(m.CornerTexCoord[7]));
            // Every triangle index is a position index.
            Assert.That(m.Triangles, Is.All.InRange(0, 5));
            Assert.That(m.Triangles.Distinct().Count(), Is.EqualTo(6));
        }

        [Test]
        public void CrlfReadsLikeLf()
        {
            var lf = "# comment\n" + SquareUvNormals + "g grp\nusemtl skin\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
            var crlf = lf.Replace("\n", "\r\n");
            var a = ObjMesh.Parse(lf, "lf.obj");
            var b = ObjMesh.Parse(crlf, "crlf.obj");
            Assert.That(b.Positions, Is.EqualTo(a.Positions));
            Assert.That(b.TexCoords, Is.EqualTo(a.TexCoords));
            Assert.That(b.Normals, Is.EqualTo(a.Normals));
            Assert.That(b.FaceStart, Is.EqualTo(a.FaceStart));
            Assert.That(b.CornerPosition, Is.EqualTo(a.CornerPosition));
            Assert.That(b.CornerTexCoord, Is.EqualTo(a.CornerTexCoord));
            Assert.That(b.CornerNormal, Is.EqualTo(a.CornerNormal));
            Assert.That(b.FaceLine, Is.EqualTo(a.FaceLine));
            Assert.That(b.Materials, Is.EqualTo(new[] { "skin" }));
            Assert.That(b.Layout.Count, Is.EqualTo(a.Layout.Count));
            foreach (var line in b.Layout)
                if (line.Text != null) Assert.That(line.Text, Does.Not.Contain("\r"));
        }

        [Test]
        public void BackslashContinuesALine()
        {
            var text =
                "v 1 \\\n2 \\\n3\n" +      // one vertex over three lines
                "v 4 5 6\n" +
                "v 7 8 9\r\n" +
                "v 1 1 \\\r\n1\r\n" +     // continuation before CRLF
                "f 1 2 \\\n3 \\\r\n4\n";
            var m = ObjMesh.Parse(text, "cont.obj");
            Assert.That(m.VertexCount, Is.EqualTo(4));
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1, 2, 3)));
            Assert.That(m.Positions[1], Is.EqualTo(new Vec3(4, 5, 6)));
            Assert.That(m.Positions[3], Is.EqualTo(new Vec3(1, 1, 1)));
            Assert.That(m.FaceCount, Is.EqualTo(1));
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2, 3 }));
            // The face starts on physical line 8 (lines 1-3 and 6-7 are the continued vertices).
            Assert.That(m.FaceLine, Is.EqualTo(new[] { 8 }));
        }

        [Test]
        public void LineNumbersCountPhysicalLinesAfterAContinuation()
        {
            var text = "v 0 0 \\\n0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 2 oops\n";
            ObjTestSupport.AssertFails(text, "cont.obj", 6, "malformed number 'oops'");
        }

        [Test]
        public void AnErrorInAContinuedStatementNamesItsFirstLine()
        {
            var text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n3 \\\n9\n";
            ObjTestSupport.AssertFails(text, "cont.obj", 4, "vertex 9");
        }

        [Test]
        public void TabsAndExtraSpacesSeparateTokens()
        {
            var m = ObjMesh.Parse("  v\t1   2\t\t3  \nv 0 0 0\n\tv 0 1 0\nf\t1  2\t 3 \n", "ws.obj");
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1, 2, 3)));
            Assert.That(m.CornerPosition, Is.EqualTo(new[] { 0, 1, 2 }));
        }

        [Test]
        public void StatementsOtherThanGeometryAreKeptInTheLayout()
        {
            var text =
                "# exported by a test\n" +
                "mtllib face.mtl\n" +
                "o Head\n" +
                Square +
                "\n" +
                "g skin\n" +
                "s 1\n" +
                "usemtl Skin\n" +
                "f 1 2 3\n" +
                "g eyes\n" +
                "s off\n" +
                "usemtl Eye\n" +
                "f 1 3 4\n" +
                "usemtl Skin\n" +
                "f 2 3 4\n";
            var m = ObjMesh.Parse(text, "layout.obj");
            Assert.That(m.Materials, Is.EqualTo(new[] { "Skin", "Eye" }));
            Assert.That(m.FaceMaterial, Is.EqualTo(new[] { 0, 1, 0 }));
            var physical = text.Split('\n');
            Assert.That(m.Layout.Count, Is.EqualTo(physical.Length - 1));
            for (int i = 0; i < m.Layout.Count; i++)
            {
                var line = m.Layout[i];
                if (physical[i].StartsWith("v "))
                {
                    Assert.That(line.Kind, Is.EqualTo(ObjLineKind.Position), physical[i]);
                    Assert.That(line.Text, Is.Null);
                }
                else
                {
                    Assert.That(line.Kind, Is.EqualTo(ObjLineKind.Verbatim), physical[i]);
                    Assert.That(line.Text, Is.EqualTo(physical[i]));
                }
            }
            Assert.That(m.Layout.Where(l => l.Kind == ObjLineKind.Position).Select(l => l.Index), Is.EqualTo(new[] { 0, 1, 2, 3 }));
        }

        [Test]
        public void FacesBeforeAnyUsemtlHaveNoMaterial()
        {
            var m = ObjMesh.Parse(Square + "f 1 2 3\nusemtl A\nf 1 3 4\n", "m.obj");
            Assert.That(m.FaceMaterial, Is.EqualTo(new[] { -1, 0 }));
        }

        [Test]
        public void WAndVertexColoursAfterXyzAreKeptButNotPartOfThePosition()
        {
            var m = ObjMesh.Parse("v 1 2 3 0.5 0.25 0.125\nv 0 0 0\nv 0 1 0\nf 1 2 3\n", "c.obj");
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1, 2, 3)));
            Assert.That(m.Layout[0].Kind, Is.EqualTo(ObjLineKind.Position));
            Assert.That(m.Layout[0].Text.Trim(), Is.EqualTo("0.5 0.25 0.125"));
            Assert.That(m.Layout[1].Text, Is.Null);
        }

        [Test]
        public void TextureCoordinateWithOnlyUHasVZero()
        {
            var m = ObjMesh.Parse(Square + "vt 0.25\nvt 0.5 0.75 0\nf 1/1 2/2 3/2\n", "vt.obj");
            Assert.That(m.TexCoords, Is.EqualTo(new[] { 0.25, 0, 0.5, 0.75 }));
        }

        [Test]
        public void KeepLayoutFalseReadsTheSameGeometryWithoutALayout()
        {
            var text = SquareUvNormals + "o x\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
            var with = ObjMesh.Parse(text, "a.obj");
            var without = ObjMesh.Parse(text, "a.obj", keepLayout: false);
            Assert.That(with.Layout, Is.Not.Null);
            Assert.That(without.Layout, Is.Null);
            Assert.That(without.Positions, Is.EqualTo(with.Positions));
            Assert.That(without.CornerNormal, Is.EqualTo(with.CornerNormal));
            Assert.That(without.Triangles, Is.EqualTo(with.Triangles));
        }

        [Test]
        public void ReadFromFileNamesTheMeshByItsPathAndSkipsAUtf8Bom()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("bom.obj");
                var body = Encoding.UTF8.GetBytes("v 1 2 3\nv 0 0 0\nv 0 1 0\nf 1 2 3\n");
                System.IO.File.WriteAllBytes(path, new byte[] { 0xEF, 0xBB, 0xBF }.Concat(body).ToArray());
                var m = ObjMesh.Read(path);
                Assert.That(m.Name, Is.EqualTo(path));
                Assert.That(m.VertexCount, Is.EqualTo(3));
                Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1, 2, 3)));
                Assert.That(m.Layout[0].Kind, Is.EqualTo(ObjLineKind.Position));
            }
        }

        [Test]
        public void WithPositionsCopiesThePositionsAndLeavesTheOriginalAlone()
        {
            var m = ObjMesh.Parse(Square + "f 1 2 3 4\n", "q.obj");
            var moved = new[] { new Vec3(9, 9, 9), new Vec3(1, 0, 0), new Vec3(1, 1, 0), new Vec3(0, 1, 0) };
            var copy = m.WithPositions(moved);
            moved[1] = new Vec3(-1, -1, -1);
            Assert.That(copy.Positions[0], Is.EqualTo(new Vec3(9, 9, 9)));
            Assert.That(copy.Positions[1], Is.EqualTo(new Vec3(1, 0, 0)));
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(0, 0, 0)));
            Assert.That(copy.CornerPosition, Is.EqualTo(m.CornerPosition));
        }

        static Vec3 TriangleAreaVector(ObjMesh m, int t)
        {
            var a = m.Positions[m.Triangles[3 * t]];
            var b = m.Positions[m.Triangles[3 * t + 1]];
            var c = m.Positions[m.Triangles[3 * t + 2]];
            return 0.5 * Vec3.Cross(b - a, c - a);
        }
    }
}
