using System;
using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>The encoding that keeps bytes that are not UTF-8 (IO.RawUtf8) and what must not change
    /// for valid text.</summary>
    public class RawUtf8Tests
    {
        [Test]
        public void EveryByteSequenceRoundTrips()
        {
            var rng = new Random(7);
            for (int pass = 0; pass < 2000; pass++)
            {
                var bytes = new byte[rng.Next(0, 40)];
                rng.NextBytes(bytes);
                // Bias towards UTF-8 lead and continuation bytes, where decoding is subtle.
                for (int i = 0; i < bytes.Length; i++) if (rng.Next(3) == 0) bytes[i] = (byte)(0x80 | (bytes[i] & 0x7F));
                var text = RawUtf8.Encoding.GetString(bytes);
                Assert.That(RawUtf8.Encoding.GetBytes(text), Is.EqualTo(bytes), BitConverter.ToString(bytes));
            }
        }

        [Test]
        public void ValidTextEncodesAsUtf8()
        {
            var text = "plain ascii, é, 日本語, 😀, \u007f\u0080\uffff";
            Assert.That(RawUtf8.Encoding.GetBytes(text), Is.EqualTo(new UTF8Encoding(false).GetBytes(text)));
            Assert.That(RawUtf8.Encoding.GetString(Encoding.UTF8.GetBytes(text)), Is.EqualTo(text));
            Assert.That(RawUtf8.Encoding.GetPreamble(), Is.Empty);
        }

        [Test]
        public void LoneSurrogatesThatStandForNoByteBecomeTheReplacementCharacter()
        {
            var fffd = new byte[] { 0xEF, 0xBF, 0xBD };
            Assert.That(RawUtf8.Encoding.GetBytes("\uD83D"), Is.EqualTo(fffd));
            Assert.That(RawUtf8.Encoding.GetBytes("\uDC00"), Is.EqualTo(fffd));
            Assert.That(RawUtf8.Encoding.GetBytes("\uDC7F"), Is.EqualTo(fffd));
            Assert.That(RawUtf8.Encoding.GetBytes("\uD83Dx"), Is.EqualTo(fffd.Concat(new[] { (byte)'x' }).ToArray()));
            Assert.That(RawUtf8.Encoding.GetBytes("\uDCFF"), Is.EqualTo(new byte[] { 0xFF }));
        }

        [Test]
        public void AStreamKeepsSurrogatePairsSplitAcrossItsBuffer()
        {
            // Pairs at every offset parity, over several 64 K buffers of AtomicFile's writer.
            var sb = new StringBuilder("a");
            for (int i = 0; i < 100000; i++) sb.Append(i % 7 == 0 ? "é" : "😀").Append(i % 5 == 0 ? "\uDCE9" : "");
            var text = sb.ToString();
            using (var temp = new TempFolder())
            {
                var path = temp.File("pairs.txt");
                AtomicFile.Write(path, w => { foreach (var chunk in Chunks(text, 777)) w.Write(chunk); });
                Assert.That(File.ReadAllBytes(path), Is.EqualTo(RawUtf8.Encoding.GetBytes(text)));
                Assert.That(RawUtf8.Encoding.GetString(File.ReadAllBytes(path)), Is.EqualTo(text));
            }
        }

        static System.Collections.Generic.IEnumerable<string> Chunks(string s, int n)
        {
            for (int i = 0; i < s.Length; i += n) yield return s.Substring(i, Math.Min(n, s.Length - i));
        }

        [Test]
        public void AStreamReaderReadsSequencesSplitAcrossBlocks()
        {
            var rng = new Random(11);
            var bytes = new byte[20000];
            rng.NextBytes(bytes);
            var utf8 = Encoding.UTF8.GetBytes("é日😀 and more 😀😀 text ");
            for (int i = 0; i + utf8.Length < bytes.Length; i += 3 * utf8.Length) Array.Copy(utf8, 0, bytes, i, utf8.Length);
            string whole = RawUtf8.Encoding.GetString(bytes);
            // A 1-byte stream buffer splits every multi-byte sequence.
            using (var reader = new StreamReader(new MemoryStream(bytes), RawUtf8.Encoding, false, 1))
                Assert.That(reader.ReadToEnd(), Is.EqualTo(whole));
            // And a sequence cut off at the very end is kept, byte for byte.
            var cut = new byte[] { (byte)'a', 0xF0, 0x9F, 0x98 };
            using (var reader = new StreamReader(new MemoryStream(cut), RawUtf8.Encoding, false, 1))
                Assert.That(RawUtf8.Encoding.GetBytes(reader.ReadToEnd()), Is.EqualTo(cut));
        }

        [Test]
        public void DecodeTakesTheFastPathOnlyForValidText()
        {
            char[] buffer = null;
            var valid = Encoding.UTF8.GetBytes("v 1 2 3 # é 😀\n");
            int n = RawUtf8.Decode(valid, 0, valid.Length, ref buffer);
            Assert.That(new string(buffer, 0, n), Is.EqualTo("v 1 2 3 # é 😀\n"));
            // A real U+FFFD in the file and a byte that is not UTF-8: both come back as they were.
            var mixed = new byte[] { (byte)'#', 0xEF, 0xBF, 0xBD, 0xFF, (byte)'x' };
            n = RawUtf8.Decode(mixed, 0, mixed.Length, ref buffer);
            Assert.That(new string(buffer, 0, n), Is.EqualTo("#\uFFFD\uDCFFx"));
            Assert.That(RawUtf8.Encoding.GetBytes(new string(buffer, 0, n)), Is.EqualTo(mixed));
        }

        [Test]
        public void DisplayableReplacesKeptBytes()
        {
            Assert.That(RawUtf8.Displayable("caf\uDCE9 😀"), Is.EqualTo("caf\uFFFD 😀"));
            var same = "no kept bytes";
            Assert.That(RawUtf8.Displayable(same), Is.SameAs(same));
        }

        [Test]
        public void JsonEscapesLoneSurrogatesSoItsFilesStayUtf8()
        {
            var json = new JsonWriter().BeginObject().Property("n", "a\uDCFFb😀\uD800").EndObject().ToString();
            Assert.That(json, Does.Contain("a\\udcffb😀\\ud800"));
            var back = (System.Collections.Generic.Dictionary<string, object>)JsonReader.Parse(json, out _);
            Assert.That(back["n"], Is.EqualTo("a\uDCFFb😀\uD800"));
            Assert.That(RawUtf8.Encoding.GetBytes(json), Is.EqualTo(new UTF8Encoding(false, true).GetBytes(json)), "valid UTF-8");
        }

        [Test]
        public void ExcerptShowsKeptBytesAsHex()
        {
            Assert.That(Excerpt.Of("x\uDCFF\uDC80y"), Is.EqualTo("x\\xFF\\x80y"));
            Assert.That(Excerpt.Of(new string('a', 79) + "😀tail"), Is.EqualTo(new string('a', 79) + "… (85 characters)"), "a pair is never cut");
        }
    }
}
