using System.Linq;
using ExpressionBasis.Correspondence;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    /// <summary>The CorrespondenceMarkers asset: a thin store over the core's MarkerSet, whose
    /// file format and validation it uses unchanged.</summary>
    public class MarkerTests
    {
        static CorrespondenceMarkers Asset(params MarkerPair[] pairs)
        {
            var m = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            foreach (var p in pairs) m.Add(p);
            return m;
        }

        [Test]
        public void SerializedPairConvertsToAndFromTheCorePair()
        {
            var named = new SerializedMarkerPair(new MarkerPair(3, 4, "chin")).ToCore();
            Assert.That((named.Source, named.Target, named.Name), Is.EqualTo((3, 4, "chin")));
            // Unity stores a missing string as "": it reads back as no name.
            var unnamed = ((SerializedMarkerPair)new MarkerPair(5, 6, "")).ToCore();
            Assert.That(unnamed.Name, Is.Null);
        }

        [Test]
        public void ValidPairsHaveNoProblems()
        {
            var m = Asset(new MarkerPair(0, 5, "nose"), new MarkerPair(9, 0));
            Assert.That(m.Validate(10, 6), Is.Empty);
        }

        [Test]
        public void ProblemsAreTheCoresByPairNumber()
        {
            var m = Asset(new MarkerPair(10, 0), new MarkerPair(1, 6, "chin"), new MarkerPair(1, 2));
            var problems = m.Validate(10, 6);
            Assert.That(problems, Is.EqualTo(m.ToMarkerSet().Validate(10, 6)));
            Assert.That(problems, Has.Count.EqualTo(3));
            Assert.That(problems[0], Does.StartWith("pair 1:").And.Contain("source vertex 10 is out of range").And.Contain("10 vertices"));
            Assert.That(problems[1], Does.StartWith("pair 2 (\"chin\"):").And.Contain("target vertex 6 is out of range"));
            Assert.That(problems[2], Does.StartWith("pair 3:").And.Contain("source vertex 1 is already used by pair 2"));
        }

        [Test]
        public void ExportIsExactlyTheCoresFile()
        {
            var m = Asset(new MarkerPair(123, 456, "left \"mouth\" corner"), new MarkerPair(7, 8));
            var core = new MarkerSet(new[] { new MarkerPair(123, 456, "left \"mouth\" corner"), new MarkerPair(7, 8) });
            Assert.That(m.ToJson(), Is.EqualTo(core.ToJson()));
            Assert.That(m.ToJson(), Does.Contain("\"format\": \"expression-basis-markers\"").And.Contain("\"version\": 1"));
        }

        [Test]
        public void ImportExportRoundTripsThroughTheCoreFormat()
        {
            var m = Asset(new MarkerPair(123, 456, "tip"), new MarkerPair(1, 2), new MarkerPair(0, 0, "ü \\ \n"));
            var json = m.ToJson();
            var other = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            other.LoadJson(json, "m.json");
            Assert.That(other.Pairs, Is.EqualTo(m.Pairs));
            Assert.That(MarkerSet.Parse(json, "m.json").Pairs, Is.EqualTo(m.Pairs.ToList()), "the core reads what the asset writes");
            Assert.That(other.ToJson(), Is.EqualTo(json));
        }

        [Test]
        public void ImportsAFileTheCommandLineReads()
        {
            const string json = "{\"format\": \"expression-basis-markers\", \"version\": 1,\n \"pairs\": [{\"source\": 123, \"target\": 456, \"name\": \"tip\"}, {\"target\": 2, \"source\": 1}]}";
            var m = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            m.LoadJson(json, "m.json");
            Assert.That(m.Pairs, Is.EqualTo(new[] { new MarkerPair(123, 456, "tip"), new MarkerPair(1, 2) }));
        }

        [Test]
        public void BadFileNamesFileAndLineAndKeepsThePairs()
        {
            var m = Asset(new MarkerPair(1, 2, "a"));
            const string json = "{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [\n{\"source\": 1, \"target\": 2},\n{\"source\": 1.5, \"target\": 2}]}";
            var e = Assert.Throws<MarkerException>(() => m.LoadJson(json, "m.json"));
            Assert.That(e.File, Is.EqualTo("m.json"));
            Assert.That(e.Line, Is.EqualTo(3));
            Assert.That(e.Message, Does.StartWith("m.json:3: pair 2"));
            Assert.That(() => m.LoadJson("{\"format\": \"other\"}", "x.json"), Throws.TypeOf<MarkerException>().With.Message.Contains("\"format\" must be"));
            Assert.That(() => m.LoadJson("{", "bad.json"), Throws.TypeOf<MarkerException>().With.Property("File").EqualTo("bad.json"));
            Assert.That(m.Pairs, Is.EqualTo(new[] { new MarkerPair(1, 2, "a") }), "a bad file changes nothing");
        }

        [Test]
        public void EditingThePairsIsSeenThroughPairsAndTheMarkerSet()
        {
            var m = Asset(new MarkerPair(1, 2), new MarkerPair(3, 4));
            var view = m.Pairs;
            m.RemoveAt(0);
            m.Add(new MarkerPair(5, 6, "n"));
            Assert.That(view, Is.EqualTo(new[] { new MarkerPair(3, 4), new MarkerPair(5, 6, "n") }));
            var set = m.ToMarkerSet();
            m.Clear();
            Assert.That(set.Pairs, Has.Count.EqualTo(2), "ToMarkerSet is a copy (the worker thread keeps it)");
            Assert.That(m.Pairs, Is.Empty);
        }
    }
}
