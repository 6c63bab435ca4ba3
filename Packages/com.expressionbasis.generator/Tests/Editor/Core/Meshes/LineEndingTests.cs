using System.IO;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Issue 7: files with CR-only line ends (classic Mac OS) read as one line, "no faces".
    /// A lone CR ends a line like LF and CRLF (one line end, not two), line numbers count it, and
    /// the writer gives LF, as it does for a CRLF template.</summary>
    public class LineEndingTests
    {
        const string Lf = "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\ng grp\nusemtl skin\nf 1/1 2/1 3/1\nf 1/1 3/1 4/1\n";

        [Test]
        public void CrOnlyReadsLikeLf()
        {
            var a = ObjMesh.Parse(Lf, "lf.obj");
            var b = ObjMesh.Parse(Lf.Replace("\n", "\r"), "cr.obj");
            Assert.That(b.Positions, Is.EqualTo(a.Positions));
            Assert.That(b.FaceStart, Is.EqualTo(a.FaceStart));
            Assert.That(b.CornerPosition, Is.EqualTo(a.CornerPosition));
            Assert.That(b.FaceLine, Is.EqualTo(new[] { 9, 10 }));
            Assert.That(b.Materials, Is.EqualTo(new[] { "skin" }));
            Assert.That(b.Layout.Select(l => (l.Kind, l.Index, l.Text)), Is.EqualTo(a.Layout.Select(l => (l.Kind, l.Index, l.Text))));
            Assert.That(b.Layout.Where(l => l.Text != null).Any(l => l.Text.Contains('\r')), Is.False);
        }

        [Test]
        public void CrOnlyFilesReadFromDisk()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("mac.obj");
                File.WriteAllText(path, Lf.Replace("\n", "\r"));
                Assert.That(ObjMesh.Read(path).FaceCount, Is.EqualTo(2));
            }
        }

        [Test]
        public void MixedLineEndsCountOneLineEach()
        {
            // LF, CRLF and CR in one file; CRLF is one line end, CR CR LF two.
            var text = "v 0 0 0\r\nv 1 0 0\rv 1 1 0\nv 0 1 0\r\r\nf 1 2 3\rf 1 3 4\r\n";
            var m = ObjMesh.Parse(text, "mixed.obj");
            Assert.That(m.VertexCount, Is.EqualTo(4));
            Assert.That(m.FaceLine, Is.EqualTo(new[] { 6, 7 }));
        }

        [Test]
        public void ErrorsCountCrOnlyLines()
        {
            ObjTestSupport.AssertFails("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\rv 1 2 z\r", "cr.obj", 5, "malformed number 'z'");
            ObjTestSupport.AssertFails("v 0 0 0\rv 1 0 0\r\nv 0 1 0\rf 1 2 9\r", "cr.obj", 4, "face refers to vertex 9");
        }

        [Test]
        public void BinaryDataIsReportedOnItsCrOnlyLine()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("bin.obj");
                File.WriteAllBytes(path, new byte[] { (byte)'v', (byte)' ', (byte)'1', (byte)'\r', (byte)'\r', (byte)'\n', (byte)'v', 0x01 });
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                Assert.That(e.Line, Is.EqualTo(3), e.Message);
            }
        }

        [Test]
        public void ABackslashBeforeALoneCrContinuesTheLine()
        {
            var m = ObjMesh.Parse("v 1 \\\r2 3\rv 0 0 0\rv 0 1 0\rf 1 2 3\r", "cont.obj");
            Assert.That(m.Positions[0], Is.EqualTo(new Vec3(1, 2, 3)));
            Assert.That(m.FaceLine, Is.EqualTo(new[] { 5 }));
        }

        [Test]
        public void ACrOnlyTemplateIsWrittenWithLfLikeACrlfOne()
        {
            var cr = ObjMesh.Parse(Lf.Replace("\n", "\r"), "cr.obj");
            var crlf = ObjMesh.Parse(Lf.Replace("\n", "\r\n"), "crlf.obj");
            Assert.That(MeshToString.Write(cr, cr.Positions), Is.EqualTo(Lf));
            Assert.That(MeshToString.Write(crlf, crlf.Positions), Is.EqualTo(Lf));
        }
    }
}
