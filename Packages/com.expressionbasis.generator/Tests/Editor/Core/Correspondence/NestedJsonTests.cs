using System.IO;
using System.Text;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>Issue 7: deeply nested JSON in --markers or --map overflowed the stack and aborted
    /// the process (exit 134). These tests run in the test process itself: before the depth limit
    /// they did not fail, they killed the test host.</summary>
    public class NestedJsonTests
    {
        static string Nested(int depth, string open = "[") 
        {
            var sb = new StringBuilder("{\"format\": \"expression-basis-markers\", \"version\": 1,\n\"pairs\": ");
            for (int i = 0; i < depth; i++) sb.Append(open);
            return sb.ToString();
        }

        [Test]
        public void FiftyThousandOpenBracketsInAMarkerFileAreRefusedWithFileAndLine()
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(Nested(50000), "deep.json"));
            Assert.That(e.Message, Does.StartWith("deep.json:2: ").And.Contain("nested").And.Contain("deeper than"));
            Assert.That(e.Message.Length, Is.LessThan(300));
        }

        [Test]
        public void DeepObjectsAreRefusedToo()
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(Nested(50000, "{\"a\":"), "deep.json"));
            Assert.That(e.Message, Does.StartWith("deep.json:2: ").And.Contain("deeper than"));
        }

        [Test]
        public void ADeeplyNestedMarkerFileOnDiskNamesTheFile()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("markers.json");
                File.WriteAllText(path, new string('[', 100000));
                var e = Assert.Throws<MarkerException>(() => MarkerSet.Read(path));
                Assert.That(e.Message, Does.StartWith(path + ":1: ").And.Contain("deeper than"));
            }
        }

        [Test]
        public void ADeeplyNestedMapIsRefusedWithFileAndLine()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("map.json");
                File.WriteAllText(path, "{\"format\": \"expression-basis-map\",\n\"version\": 1,\n\"alignment\": " + new string('[', 50000));
                var fingerprint = MeshFingerprint.Of(3, new[] { 0, 1, 2 });
                var e = Assert.Throws<MarkerException>(() => MapFile.Read(path, fingerprint, fingerprint));
                Assert.That(e.Message, Does.StartWith(path + ":3: ").And.Contain("deeper than"));
            }
        }

        [Test]
        public void NestingOurFormatsUseStillReads()
        {
            // Depth 3 (object → array → object) is what the formats need; well inside the limit.
            var m = MarkerSet.Parse("{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [{\"source\": 1, \"target\": 2, \"name\": \"x\"}]}", "m.json");
            Assert.That(m.Pairs.Count, Is.EqualTo(1));
            Assert.That(Json.JsonReader.Parse(new string('[', 60) + new string(']', 60), out _), Is.Not.Null);
        }
    }
}
