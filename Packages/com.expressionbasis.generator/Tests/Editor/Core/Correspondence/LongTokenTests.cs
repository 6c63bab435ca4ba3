using System.IO;
using ExpressionBasis.Correspondence;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>Issue 7: a 200 MB number or index was echoed whole into the message. A message
    /// quotes at most 80 characters of a token, then says how long it was.</summary>
    public class LongTokenTests
    {
        const int Huge = 4 << 20; // 4 M characters: enough to show the message does not grow with it
        const string Head = "{\"format\": \"expression-basis-markers\", \"version\": 1,\n\"pairs\": [";

        /// <summary>The start of a message, so that a failing test does not print megabytes.</summary>
        internal static string Start(string s) => s.Length <= 400 ? s : s.Substring(0, 400) + "…";

        static void AssertShort(MarkerException e, string file, int line)
        {
            Assert.That(e.Message.Length, Is.LessThan(400), Start(e.Message));
            Assert.That(e.Message, Does.StartWith($"{file}:{line}: "));
            Assert.That(e.Message, Does.Contain(Huge.ToString()).Or.Contain((Huge + 1).ToString()), "says how long the token was");
        }

        [Test]
        public void AHugeNumberIsQuotedShort()
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(Head + "{\"source\": 1" + new string('1', Huge) + "x", "m.json"));
            AssertShort(e, "m.json", 2);
            Assert.That(e.Message, Does.Contain("malformed number '1111").And.Contain("… (" + (Huge + 1) + " characters)"));
        }

        [Test]
        public void AHugeNumberThatParsesIsQuotedShortAsAnIndex()
        {
            // 4 M digits of "1." parse (to 1.111…) but are no index; the message quotes the number
            // read, which was already short before issue 7 (kept here as a guard).
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(Head + "\n{\"source\": 1." + new string('1', Huge - 2) + ", \"target\": 3}]}", "m.json"));
            Assert.That(e.Message.Length, Is.LessThan(400), Start(e.Message));
            Assert.That(e.Message, Does.StartWith("m.json:3: ").And.Contain("pair 1"));
        }

        [Test]
        public void AHugeRepeatedKeyIsQuotedShort()
        {
            var key = new string('k', Huge);
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse("{\"" + key + "\": 1,\n\"" + key + "\": 2}", "m.json"));
            AssertShort(e, "m.json", 2);
            Assert.That(e.Message, Does.Contain("appears twice"));
        }

        [Test]
        public void AHugeMarkerNameIsQuotedShortInTheChecks()
        {
            var set = new MarkerSet(new[] { new MarkerPair(1, 2), new MarkerPair(1, 3, new string('n', Huge)) });
            var problems = set.Validate(10, 10);
            Assert.That(problems.Count, Is.EqualTo(1));
            Assert.That(problems[0], Does.StartWith("pair 2 (\"nnnn").And.Contain(Huge + " characters"));
            foreach (var p in problems) Assert.That(p.Length, Is.LessThan(400), Start(p));
        }

        [Test]
        public void AHugeStringWhereAMapWantsAnIndexIsQuotedShort()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("map.json");
                var fingerprint = MapFixtures.OneTriangle;
                var text = MapFile.ToJson(MapFixtures.OneTriangleMap());
                File.WriteAllText(path, text.Replace("\"source\": [0]", "\"source\": [\"" + new string('7', Huge) + "\"]"));
                var e = Assert.Throws<MarkerException>(() => MapFile.Read(path, fingerprint, fingerprint));
                Assert.That(e.Message.Length, Is.LessThan(400 + path.Length), Start(e.Message));
                Assert.That(e.Message, Does.StartWith(path + ":").And.Contain("\"source\"[0] in \"pairs\""));
                Assert.That(e.Message, Does.Contain(Huge + " characters"));
            }
        }

        [Test]
        public void ControlCharactersInATokenArePrintable()
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse("{\"a\": 1,\n\"a\u0007\u001b[2J\": 2, \"a\u0007\u001b[2J\": 3}", "m.json"));
            Assert.That(e.Message, Does.Contain("\\u0007\\u001B[2J"));
            Assert.That(e.Message.IndexOf('\u001b'), Is.EqualTo(-1), "no raw escape character reaches the terminal");
        }

        [Test]
        public void ALoneCarriageReturnEndsAJsonLine()
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse("{\"format\": \"expression-basis-markers\",\r\"version\": 1,\r\"pairs\": [\r{\"source\": -1, \"target\": 2}]}", "m.json"));
            Assert.That(e.Message, Does.StartWith("m.json:4: "));
            var crlf = Assert.Throws<MarkerException>(() => MarkerSet.Parse("{\"format\": \"expression-basis-markers\",\r\n\"version\": 1,\r\n\"pairs\": [\r\n{\"source\": -1, \"target\": 2}]}", "m.json"));
            Assert.That(crlf.Message, Does.StartWith("m.json:4: "));
        }
    }
}
