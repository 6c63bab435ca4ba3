using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    public class MarkerTests
    {
        [Test]
        public void ValidPairsHaveNoProblems()
        {
            var pairs = new List<MarkerPair> { new MarkerPair(0, 5, "nose"), new MarkerPair(9, 0) };
            Assert.That(MarkerValidation.Problems(pairs, 10, 6), Is.Empty);
        }

        [Test]
        public void OutOfRangeIndicesAreReportedWithTheMeshSize()
        {
            var pairs = new List<MarkerPair> { new MarkerPair(10, 0), new MarkerPair(1, -1, "chin") };
            var problems = MarkerValidation.Problems(pairs, 10, 6);
            Assert.That(problems, Has.Count.EqualTo(2));
            Assert.That(problems[0], Does.Contain("source vertex 10 is out of range").And.Contain("10 vertices"));
            Assert.That(problems[1], Does.Contain("marker 2 (chin)").And.Contain("target vertex -1"));
        }

        [Test]
        public void DuplicateVerticesAreReported()
        {
            var pairs = new List<MarkerPair> { new MarkerPair(1, 2), new MarkerPair(1, 3), new MarkerPair(4, 2) };
            var problems = MarkerValidation.Problems(pairs, 10, 10);
            Assert.That(problems, Has.Count.EqualTo(2));
            Assert.That(problems[0], Does.Contain("source vertex 1 is already used by marker 1"));
            Assert.That(problems[1], Does.Contain("target vertex 2 is already used by marker 1"));
        }

        [Test]
        public void JsonRoundTrip()
        {
            var pairs = new List<MarkerPair> { new MarkerPair(123, 456, "left \"mouth\" corner"), new MarkerPair(7, 8) };
            string json = MarkerJson.Write(pairs);
            Assert.That(json, Does.Contain("\"format\": \"expression-basis-markers\"").And.Contain("\"version\": 1"));
            Assert.That(MarkerJson.Read(json, "m.json"), Is.EqualTo(pairs));
        }

        [Test]
        public void ReadsTheCommandLineFormat()
        {
            const string json = "{\"format\": \"expression-basis-markers\", \"version\": 1,\n \"pairs\": [{\"source\": 123, \"target\": 456, \"name\": \"tip\"}, {\"target\": 2, \"source\": 1}]}";
            var pairs = MarkerJson.Read(json, "m.json");
            Assert.That(pairs, Is.EqualTo(new[] { new MarkerPair(123, 456, "tip"), new MarkerPair(1, 2) }));
        }

        [Test]
        public void BadFilesNameFileAndLine()
        {
            const string json = "{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [\n{\"source\": 1, \"target\": 2},\n{\"source\": 1.5, \"target\": 2}]}";
            var e = Assert.Throws<MarkerFormatException>(() => MarkerJson.Read(json, "m.json"));
            Assert.That(e.File, Is.EqualTo("m.json"));
            Assert.That(e.Line, Is.EqualTo(3));
            Assert.That(e.Message, Does.StartWith("m.json:3: pair 2"));
            Assert.That(() => MarkerJson.Read("{\"format\": \"other\"}", "x.json"), Throws.TypeOf<MarkerFormatException>().With.Message.Contains("not a marker file"));
            Assert.That(() => MarkerJson.Read("{\"format\": \"expression-basis-markers\",\n\"version\": 1, \"pairs\": [", "y.json"), Throws.TypeOf<MarkerFormatException>().With.Property("Line").EqualTo(2));
        }

        [Test]
        public void AssetImportsAndExportsAndKeepsPairsOnABadFile()
        {
            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            markers.Add(new MarkerPair(1, 2, "a"));
            var json = markers.ToJson();
            var other = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            other.LoadJson(json, "m.json");
            Assert.That(other.Pairs, Is.EqualTo(markers.Pairs));
            Assert.That(() => other.LoadJson("{", "bad.json"), Throws.TypeOf<MarkerFormatException>());
            Assert.That(other.Pairs, Has.Count.EqualTo(1));
            Assert.That(other.Validate(2, 2), Has.Count.EqualTo(1), "target 2 is out of range for 2 vertices");
        }
    }
}
