using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Issue 7: comments and names with bytes that are not UTF-8 came out as U+FFFD. The
    /// target's layout is written back byte for byte, while a valid UTF-8 'é' stays one character
    /// and names that go elsewhere (glTF, Unity) are valid Unicode.</summary>
    public class NonUtf8BytesTests
    {
        static byte[] Bytes(params object[] parts)
        {
            var list = new List<byte>();
            foreach (var p in parts)
            {
                if (p is string s) list.AddRange(Encoding.UTF8.GetBytes(s));
                else list.AddRange((byte[])p);
            }
            return list.ToArray();
        }

        /// <summary>Comment and group name with 0xFF 0xFE and a UTF-8 'é' (C3 A9), a Latin-1 'é'
        /// (E9) in a material, and the awkward cases of UTF-8 decoding elsewhere.</summary>
        static readonly byte[] Target = Bytes(
            "# comment ", new byte[] { 0xFF, 0xFE }, " and é\n",
            "g grp", new byte[] { 0xFF, 0xFE }, "é\n",
            "usemtl caf", new byte[] { 0xE9 }, "\n",
            "o truncated ", new byte[] { 0xE2, 0x82 }, " lone ", new byte[] { 0x80 }, " overlong ", new byte[] { 0xC0, 0xAF },
            " surrogate ", new byte[] { 0xED, 0xA0, 0x80 }, " emoji ", new byte[] { 0xF0, 0x9F, 0x98, 0x80 }, " cut ", new byte[] { 0xF0, 0x9F, 0x98 }, "\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0 ", new byte[] { 0xFE }, "\nv 0 1 0\n",
            "f 1 2 3 # tri ", new byte[] { 0xFF }, "\n",
            "usemtl caf", new byte[] { 0xC3, 0xA9 }, "\n",
            "f 1 3 4\n",
            "# last ", new byte[] { 0xFF }, "\n");

        static ObjMesh ReadTarget(TempFolder temp)
        {
            var path = temp.File("target.obj");
            File.WriteAllBytes(path, Target);
            return ObjMesh.Read(path);
        }

        [Test]
        public void TheLayoutIsWrittenBackByteForByteThroughAStream()
        {
            using (var temp = new TempFolder())
            {
                var m = ReadTarget(temp);
                var output = temp.File("out.obj");
                AtomicFile.Write(output, w => MeshToString.Write(w, m, m.Positions));
                Assert.That(File.ReadAllBytes(output), Is.EqualTo(Target));
            }
        }

        [Test]
        public void TheLayoutIsWrittenBackByteForByteThroughAString()
        {
            using (var temp = new TempFolder())
            {
                var m = ReadTarget(temp);
                var output = temp.File("out.obj");
                AtomicFile.WriteAllText(output, MeshToString.Write(m, m.Positions));
                Assert.That(File.ReadAllBytes(output), Is.EqualTo(Target));
                // And again: read what was written, write it: still the same bytes.
                var again = ObjMesh.Read(output);
                AtomicFile.WriteAllText(output, MeshToString.Write(again, again.Positions));
                Assert.That(File.ReadAllBytes(output), Is.EqualTo(Target));
            }
        }

        [Test]
        public void NewPositionsChangeOnlyTheNumbers()
        {
            using (var temp = new TempFolder())
            {
                var m = ReadTarget(temp);
                var output = temp.File("out.obj");
                var moved = m.Positions.Select(p => p * 2).ToArray();
                AtomicFile.Write(output, w => MeshToString.Write(w, m, moved));
                var written = File.ReadAllBytes(output);
                Assert.That(Lines(written).Where(l => !l.StartsWith(Ascii("v "))), Is.EqualTo(Lines(Target).Where(l => !l.StartsWith(Ascii("v ")))));
                Assert.That(ObjMesh.Read(output).Positions, Is.EqualTo(moved));
            }
        }

        [Test]
        public void ValidUtf8StaysOneCharacterAndNamesAreValidUnicode()
        {
            using (var temp = new TempFolder())
            {
                var m = ReadTarget(temp);
                // The Latin-1 é is one byte that is not UTF-8; the UTF-8 é a character: two materials.
                Assert.That(m.Materials, Is.EqualTo(new[] { "caf\uFFFD", "café" }));
                Assert.That(m.FaceMaterial, Is.EqualTo(new[] { 0, 1 }));
                Assert.That(m.Layout[1].Text, Does.EndWith("é"));
            }
        }

        [Test]
        public void ABadByteInANumberIsShownAsHexInTheMessage()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("bad.obj");
                File.WriteAllBytes(path, Bytes("v 0 0 0\nv 1 0 0\nv 0 1 ", new byte[] { 0xFF }, "\nf 1 2 3\n"));
                var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
                Assert.That(e.Message, Does.StartWith(path + ":3: ").And.Contain("malformed number '\\xFF'"));
            }
        }

        static byte[] Ascii(string s) => Encoding.ASCII.GetBytes(s);

        static IEnumerable<byte[]> Lines(byte[] b)
        {
            int start = 0;
            for (int i = 0; i < b.Length; i++)
                if (b[i] == (byte)'\n') { yield return b.Skip(start).Take(i - start).ToArray(); start = i + 1; }
        }
    }

    internal static class ByteArrayExtensions
    {
        public static bool StartsWith(this byte[] a, byte[] prefix) => a.Length >= prefix.Length && a.Take(prefix.Length).SequenceEqual(prefix);
    }
}
