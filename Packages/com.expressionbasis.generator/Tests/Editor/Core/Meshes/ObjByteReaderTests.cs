using System;
using System.IO;
using System.Text;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>
    /// A file read without its layout takes the byte path (ObjByteReader), with its layout the text
    /// path: on every file, valid or not, both must give the same mesh or the same error (file,
    /// line, wording), and ReadPositions (a source expression's read) the same positions or error. Seeded mutations of a valid file cover the statements, the index forms, the
    /// line ends and the bytes each path treats specially.
    /// </summary>
    public class ObjByteReaderTests
    {
        const string Valid =
            "# header é\nmtllib m.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5 0.2 0.3\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
            "vn 0 0 1\ng group\nusemtl skin\ns 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\nf 1//1 2//1 3//1\n" +
            "usemtl eye\nf 1/1 2/2 3/3\nf 1 2 4\nv 1.2345678901234567 -3e-5 1.2345678901234567890\nv +2 .5 1E0\nf 5 6 1\n";

        [Test]
        public void MutatedFilesReadTheSameOnBothPaths()
        {
            var random = new Random(20261215);
            const string alphabet = "vtnf/ -0123456789.eE#\\\n\r\t\f\vaNIinf,+gou\u00e9\u00a0\u0085\0";
            int reads = 0, failures = 0;
            using (var folder = new TempFolder())
            {
                for (int iteration = 0; iteration < 1500; iteration++)
                {
                    var sb = new StringBuilder(Valid);
                    int edits = random.Next(5);
                    for (int e = 0; e < edits; e++)
                    {
                        int at = random.Next(sb.Length + 1);
                        switch (random.Next(3))
                        {
                            case 0: sb.Insert(at, alphabet[random.Next(alphabet.Length)]); break;
                            case 1: if (at < sb.Length) sb.Remove(at, 1); break;
                            default: if (at < sb.Length) sb[at] = alphabet[random.Next(alphabet.Length)]; break;
                        }
                    }
                    var bytes = Encoding.UTF8.GetBytes(sb.ToString());
                    if (random.Next(8) == 0) bytes[random.Next(bytes.Length)] = (byte)(0x80 + random.Next(0x80)); // not UTF-8
                    var path = folder.File($"m{iteration}.obj");
                    File.WriteAllBytes(path, random.Next(10) == 0 ? Prefix(new byte[] { 0xEF, 0xBB, 0xBF }, bytes) : bytes);
                    if (SameOnBothPaths(path)) reads++;
                    else failures++;
                }
            }
            Assert.That(reads, Is.GreaterThan(100), "some mutations stay valid");
            Assert.That(failures, Is.GreaterThan(100), "some mutations break the file");
        }

        [Test]
        public void IctFilesReadTheSameOnBothPaths()
        {
            var ict = SharedData.IctOrIgnore();
            foreach (var name in new[] { "generic_neutral_mesh", "jawOpen", "eyeBlink_L", "identity003" })
                Assert.That(SameOnBothPaths(Path.Combine(ict, name + ".obj")), Is.True, name);
        }

        /// <summary>True where both read the file (and gave the same mesh), false where both refused
        /// it with the same message.</summary>
        static bool SameOnBothPaths(string path)
        {
            ObjMesh bytePath = null, textPath = null;
            string byteError = null, textError = null;
            try { bytePath = ObjMesh.Read(path, keepLayout: false); } catch (ObjFormatException e) { byteError = e.Message; }
            try { textPath = ObjMesh.Read(path, keepLayout: true); } catch (ObjFormatException e) { textError = e.Message; }
            Geometry.Vec3[] positionsOnly = null;
            string positionsError = null;
            try { positionsOnly = ObjMesh.ReadPositions(path); } catch (ObjFormatException e) { positionsError = e.Message; }
            var what = File.ReadAllText(path);
            Assert.That(byteError, Is.EqualTo(textError), what);
            Assert.That(positionsError, Is.EqualTo(textError), what);
            if (textError != null) return false;
            Assert.That(positionsOnly, Is.EqualTo(textPath.Positions), what);
            Assert.That(bytePath.Name, Is.EqualTo(textPath.Name));
            Assert.That(bytePath.Positions, Is.EqualTo(textPath.Positions), what);
            Assert.That(bytePath.TexCoords, Is.EqualTo(textPath.TexCoords), what);
            Assert.That(bytePath.Normals, Is.EqualTo(textPath.Normals), what);
            Assert.That(bytePath.FaceStart, Is.EqualTo(textPath.FaceStart), what);
            Assert.That(bytePath.CornerPosition, Is.EqualTo(textPath.CornerPosition), what);
            Assert.That(bytePath.CornerTexCoord, Is.EqualTo(textPath.CornerTexCoord), what);
            Assert.That(bytePath.CornerNormal, Is.EqualTo(textPath.CornerNormal), what);
            Assert.That(bytePath.FaceLine, Is.EqualTo(textPath.FaceLine), what);
            Assert.That(bytePath.FaceMaterial, Is.EqualTo(textPath.FaceMaterial), what);
            Assert.That(bytePath.Materials, Is.EqualTo(textPath.Materials), what);
            Assert.That(bytePath.FaceGroup, Is.EqualTo(textPath.FaceGroup), what);
            Assert.That(bytePath.Groups, Is.EqualTo(textPath.Groups), what);
            Assert.That(bytePath.Triangles, Is.EqualTo(textPath.Triangles), what);
            Assert.That(bytePath.TriangleFace, Is.EqualTo(textPath.TriangleFace), what);
            Assert.That(bytePath.Layout, Is.Null);
            return true;
        }

        static byte[] Prefix(byte[] a, byte[] b)
        {
            var r = new byte[a.Length + b.Length];
            a.CopyTo(r, 0);
            b.CopyTo(r, a.Length);
            return r;
        }
    }
}
