using System;
using System.Text;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Seeded mutations of a valid file: the reader either reads it or stops with an
    /// ObjFormatException naming a line — never another exception, never a non-finite position.</summary>
    public class ObjFuzzTests
    {
        const string Valid =
            "# header\nmtllib m.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
            "vn 0 0 1\ng group\nusemtl skin\ns 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\n";

        [Test]
        public void MutatedFilesReadOrFailWithALine()
        {
            var random = new Random(1234);
            const string alphabet = "v f/ -0123456789.eE#\\\n\r\tnaNIinf,+";
            int failures = 0, reads = 0;
            for (int iteration = 0; iteration < 3000; iteration++)
            {
                var sb = new StringBuilder(Valid);
                int edits = 1 + random.Next(4);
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
                var text = sb.ToString();
                try
                {
                    var mesh = ObjMesh.Parse(text, "fuzz.obj");
                    reads++;
                    foreach (var p in mesh.Positions) Assert.That(p.IsFinite, Is.True, text);
                    foreach (var i in mesh.Triangles) Assert.That(i, Is.InRange(0, mesh.VertexCount - 1), text);
                    MeshToString.Write(mesh, mesh.Positions); // whatever reads must write back
                }
                catch (ObjFormatException e)
                {
                    failures++;
                    Assert.That(e.Line, Is.GreaterThan(0), e.Message);
                    Assert.That(e.Message, Does.StartWith("fuzz.obj:"));
                }
            }
            Assert.That(reads, Is.GreaterThan(100), "some mutations stay valid");
            Assert.That(failures, Is.GreaterThan(100), "some mutations break the file");
        }
    }
}
