using System.IO;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Issue 7: a 200 MB number or index was echoed whole into the message (200–400 MB on
    /// stderr, gigabytes of memory). A message quotes at most 80 characters of a token, then its
    /// length.</summary>
    public class ObjLongTokenTests
    {
        const int Huge = 4 << 20;
        const string Triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

        static string Start(string s) => s.Length <= 400 ? s : s.Substring(0, 400) + "…";

        static ObjFormatException Fails(string text, int line, string fragment)
        {
            var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Parse(text, "big.obj"));
            Assert.That(e.Message.Length, Is.LessThan(400), Start(e.Message));
            ObjTestSupport.AssertNames(e, "big.obj", line, fragment);
            return e;
        }

        [Test]
        public void AHugeNumberIsQuotedShort()
        {
            var e = Fails(Triangle + "v 1 2 3" + new string('4', Huge) + "x\nf 1 2 3\n", 4, "malformed number '34444");
            Assert.That(e.Problem, Does.Contain("… (" + (Huge + 2) + " characters)' in vertex position z"));
        }

        [Test]
        public void AHugeIndexIsQuotedShort()
        {
            Fails(Triangle + "f 1 2 3" + new string('9', Huge) + "x\n", 4, "malformed vertex index '3999");
            Fails(Triangle + "f 1 2 3/" + new string('7', Huge) + "\n", 4, "malformed texture coordinate index '7777");
        }

        [Test]
        public void AHugeCornerIsQuotedShort()
        {
            Fails(Triangle + "vt 0 0\nf 1/1 2 3/1" + new string('1', Huge) + "\n", 5, "face corner '2' uses another index form");
            Fails(Triangle + "f 1 2 0/" + new string('1', Huge) + "\n", 4, "index 0 in face corner '0/1111");
            Fails(Triangle + "f 1 2 -9" + new string('9', 8) + "/" + new string('1', Huge) + "\n", 4, "reaches before the first vertex");
        }

        [Test]
        public void AHugeNumberInAFileIsQuotedShort()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("big.obj");
                File.WriteAllText(path, Triangle + "v 1 2 3e" + new string('9', Huge) + "\nf 1 2 3\n");
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                Assert.That(e.Message.Length, Is.LessThan(400 + path.Length), Start(e.Message));
                Assert.That(e.Message, Does.StartWith(path + ":4: ").And.Contain("(" + (Huge + 2) + " characters)"));
            }
        }

        [Test]
        public void ShortTokensAreQuotedWhole()
        {
            Fails(Triangle + "v 1 2 oops\n", 4, "malformed number 'oops' in vertex position z");
        }
    }
}
