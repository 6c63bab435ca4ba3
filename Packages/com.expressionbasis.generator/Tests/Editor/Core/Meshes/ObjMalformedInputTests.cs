using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Each kind of bad input stops with an <see cref="ObjFormatException"/> whose
    /// message reads "file:line: problem".</summary>
    [TestFixture]
    public class ObjMalformedInputTests
    {
        const string Tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"; // lines 1-3

        [TestCase("v 1,5 2 3", "malformed number '1,5'")]
        [TestCase("v 1.0.0 2 3", "malformed number '1.0.0'")]
        [TestCase("v 1 2 abc", "malformed number 'abc'")]
        [TestCase("v 1 2 3e", "malformed number '3e'")]
        [TestCase("v 0x10 2 3", "malformed number '0x10'")]
        [TestCase("v 1 2", "missing vertex position z")]
        [TestCase("v", "missing vertex position x")]
        [TestCase("vt 0.5 zero", "malformed number 'zero'")]
        [TestCase("vt", "missing texture coordinate u")]
        [TestCase("vn 0 0 1O", "malformed number '1O'")]
        [TestCase("vn 0 1", "missing normal z")]
        public void MalformedNumber(string badLine, string problem)
        {
            ObjTestSupport.AssertFails(Tri + badLine + "\nf 1 2 3\n", "bad.obj", 4, problem);
        }

        [TestCase("f 1 2 x", "malformed vertex index 'x'")]
        [TestCase("f 1 2 3.0", "malformed vertex index '3.0'")]
        [TestCase("f 1 2 99999999999", "malformed vertex index '99999999999'")]
        [TestCase("f 1/a 2/1 3/1", "malformed texture coordinate index 'a'")]
        [TestCase("f 1//n 2//1 3//1", "malformed normal index 'n'")]
        public void MalformedIndex(string badLine, string problem)
        {
            ObjTestSupport.AssertFails(Tri + "vt 0 0\nvn 0 0 1\n" + badLine + "\n", "idx.obj", 6, problem);
        }

        [Test]
        public void PositiveVertexIndexBeyondTheLast()
        {
            var e = ObjTestSupport.AssertFails(Tri + "f 1 2 3\nf 1 2 4\n", "range.obj", 5, "vertex 4");
            Assert.That(e.Problem, Does.Contain("only 3"));
        }

        [Test]
        public void PositiveIndexBeyondTheLastIsReportedOnItsOwnLineEvenWhenMoreFacesFollow()
        {
            ObjTestSupport.AssertFails(Tri + "f 1 2 7\nf 1 2 3\nf 3 2 1\n", "range.obj", 4, "vertex 7");
        }

        [Test]
        public void PositiveTexCoordAndNormalIndicesBeyondTheLast()
        {
            ObjTestSupport.AssertFails(Tri + "vt 0 0\nvt 1 0\nf 1/1 2/2 3/3\n", "vt.obj", 6, "texture coordinate 3");
            ObjTestSupport.AssertFails(Tri + "vn 0 0 1\nf 1//1 2//1 3//2\n", "vn.obj", 5, "normal 2");
        }

        [Test]
        public void IndexZero()
        {
            ObjTestSupport.AssertFails(Tri + "f 0 1 2\n", "zero.obj", 4, "index 0");
            ObjTestSupport.AssertFails(Tri + "vt 0 0\nf 1/0 2/1 3/1\n", "zero.obj", 5, "texture coordinate index 0");
            ObjTestSupport.AssertFails(Tri + "vn 0 0 1\nf 1//1 2//0 3//1\n", "zero.obj", 5, "normal index 0");
        }

        [Test]
        public void NegativeIndexBeforeTheFirstElement()
        {
            ObjTestSupport.AssertFails(Tri + "f -1 -2 -4\n", "neg.obj", 4, "-4");
            // Relative indices count what is defined so far, not what the whole file defines.
            ObjTestSupport.AssertFails("v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 1 0\n", "neg.obj", 3, "reaches before the first vertex");
            ObjTestSupport.AssertFails("f -1 -2 -3\n" + Tri, "neg.obj", 1, "vertex");
            ObjTestSupport.AssertFails(Tri + "vt 0 0\nf 1/-1 2/-1 3/-2\n", "neg.obj", 5, "texture coordinate");
            ObjTestSupport.AssertFails(Tri + "vn 0 0 1\nf 1//-2 2//-1 3//-1\n", "neg.obj", 5, "normal");
        }

        [TestCase("f 1 2", 2)]
        [TestCase("f 1", 1)]
        [TestCase("f", 0)]
        [TestCase("f 1/1/1 2/1/1", 2)]
        public void FaceWithFewerThanThreeVertices(string face, int corners)
        {
            var e = ObjTestSupport.AssertFails(Tri + "vt 0 0\nvn 0 0 1\n" + face + "\n", "short.obj", 6, "at least 3");
            Assert.That(e.Problem, Does.Contain(corners.ToString()));
        }

        [TestCase("v NaN 0 0", "NaN")]
        [TestCase("v 0 Infinity 0", "Infinity")]
        [TestCase("v 0 0 -Infinity", "-Infinity")]
        [TestCase("vt NaN 0", "NaN")]
        [TestCase("vn 0 Infinity 0", "Infinity")]
        public void NaNAndInfinity(string badLine, string token)
        {
            var e = ObjTestSupport.AssertFails(Tri + badLine + "\nf 1 2 3\n", "nan.obj", 4, "finite");
            Assert.That(e.Problem, Does.Contain("'" + token + "'"));
        }

        [TestCase("v 1e400 0 0")]
        [TestCase("v 0 -1e309 0")]
        [TestCase("v nan 0 0")]
        [TestCase("v inf 0 0")]
        public void OverflowAndOtherSpellingsOfNonFiniteNumbersAreRefused(string badLine)
        {
            // Whether the runtime reads these as infinity/NaN or not at all, they are refused.
            ObjTestSupport.AssertFails(Tri + badLine + "\nf 1 2 3\n", "big.obj", 4);
        }

        [Test]
        public void MixedIndexFormsInOneFace()
        {
            ObjTestSupport.AssertFails(Tri + "vt 0 0\nf 1/1 2 3/1\n", "mixed.obj", 5, "index form");
        }

        [TestCase("")]
        [TestCase("\n")]
        [TestCase("   \r\n\t\r\n")]
        public void EmptyFile(string text)
        {
            var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Parse(text, "empty.obj"));
            Assert.That(e.File, Is.EqualTo("empty.obj"));
            Assert.That(e.Line, Is.GreaterThanOrEqualTo(1));
            Assert.That(e.Message, Does.StartWith($"empty.obj:{e.Line}: "));
            Assert.That(e.Problem, Does.Contain("empty"));
        }

        [Test]
        public void EmptyFileOnDisk()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("empty.obj");
                File.WriteAllBytes(path, new byte[0]);
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                ObjTestSupport.AssertNames(e, path, 1, "empty");
            }
        }

        [Test]
        public void CommentsOnlyIsNotAMesh()
        {
            ObjTestSupport.AssertFails("# nothing\n# here\n", "comments.obj", 2, "no vertex positions");
        }

        [Test]
        public void BinaryFileWithNulBytes()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("binary.obj");
                var bytes = Encoding.ASCII.GetBytes("v 0 0 0\nv 1 0 0\n").Concat(new byte[] { 0x00, 0x01, 0xFF, 0x00, 0x7F, 0x0A, 0x00 }).ToArray();
                File.WriteAllBytes(path, bytes);
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                ObjTestSupport.AssertNames(e, path, 3, "binary");
            }
        }

        [Test]
        public void BinaryFileThatStartsLikeAPng()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("image.obj");
                File.WriteAllBytes(path, new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 0x0D, 0x49, 0x48, 0x44, 0x52 });
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                ObjTestSupport.AssertNames(e, path, 2, "binary");
            }
        }

        [Test]
        public void NulCharacterInText()
        {
            ObjTestSupport.AssertFails(Tri + "f 1 2 3\n\0\0\0", "nul.obj", 5, "binary");
        }

        [Test]
        public void VerticesButNoFaces()
        {
            ObjTestSupport.AssertFails(Tri, "nofaces.obj", 3, "no faces");
            ObjTestSupport.AssertFails(Tri + "vt 0 0\n# done", "nofaces.obj", 5, "no faces");
        }

        [Test]
        public void VerticesButNoFacesOnDisk()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("points.obj");
                File.WriteAllText(path, Tri.Replace("\n", "\r\n"));
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                ObjTestSupport.AssertNames(e, path, 3, "no faces");
            }
        }

        [Test]
        public void ErrorOnDiskNamesThePathAndLine()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("broken.obj");
                File.WriteAllText(path, "# header\r\n" + Tri.Replace("\n", "\r\n") + "f 1 2 3\r\nv 0 0 1,0\r\n");
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                ObjTestSupport.AssertNames(e, path, 6, "malformed number '1,0'");
                Assert.That(e.Message, Does.Contain("broken.obj:6:"));
            }
        }

        [Test]
        public void CrlfLineNumbersAreCountedOnce()
        {
            ObjTestSupport.AssertFails((Tri + "f 1 2 3\n\n\nv 1 2 z\n").Replace("\n", "\r\n"), "crlf.obj", 7, "malformed number 'z'");
        }

        [Test]
        public void MissingFileNamesThePath()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("does-not-exist.obj");
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                Assert.That(e.File, Is.EqualTo(path));
                Assert.That(e.Line, Is.EqualTo(0));
                Assert.That(e.Message, Does.StartWith(path + ": "));
                Assert.That(e.Problem, Does.Contain("cannot be read"));
            }
        }

        [Test]
        public void ExceptionMessageFormat()
        {
            var withLine = new ObjFormatException("face.obj", 12, "malformed number '1,5' in vertex position x");
            Assert.That(withLine.Message, Is.EqualTo("face.obj:12: malformed number '1,5' in vertex position x"));
            var withoutLine = new ObjFormatException("face.obj", 0, "cannot be read");
            Assert.That(withoutLine.Message, Is.EqualTo("face.obj: cannot be read"));
        }
    }
}
