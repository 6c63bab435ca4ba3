using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Landmarks;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>The landmarks file (a template's named vertices) and the suggested markers' optional confidence.</summary>
    public class LandmarkFileTests
    {
        const string Header = "{\"format\": \"expression-basis-landmarks\", \"version\": 1, \"landmarks\": [\n";

        [Test]
        public void LandmarksSurviveARoundTrip()
        {
            var set = new LandmarkSet(new[] { new Landmark("eye_outer_R", 123), new Landmark("nose_tip", 0), new Landmark("eye_outer_L", 77) });
            var back = LandmarkSet.Parse(set.ToJson(), "L.json");
            Assert.That(back.Landmarks.Select(l => (l.Name, l.Vertex)), Is.EqualTo(set.Landmarks.Select(l => (l.Name, l.Vertex))));
            Assert.That(back.Counterparts(), Is.EqualTo(new[] { 2, -1, 0 }));
        }

        [TestCase("{\"format\": \"x\", \"version\": 1, \"landmarks\": []}", "L.json:1: \"format\" must be \"expression-basis-landmarks\"")]
        [TestCase("{\"format\": \"expression-basis-landmarks\", \"version\": 2, \"landmarks\": []}", "version 2 is not supported")]
        [TestCase(Header + "{\"name\": \"a\", \"vertex\": 1},\n{\"name\": \"a\", \"vertex\": 2}]}", "L.json:3: landmark 2: the name \"a\" is already used by landmark 1")]
        [TestCase(Header + "{\"name\": \"a\", \"vertex\": 1},\n{\"name\": \"b\", \"vertex\": 1}]}", "L.json:3: landmark 2 (\"b\"): vertex 1 is already landmark 1")]
        [TestCase(Header + "{\"name\": \"a\", \"vertex\": -1}]}", "L.json:2: landmark 1 (\"a\"): \"vertex\" is -1, not a 0-based vertex index")]
        [TestCase(Header + "{\"name\": \"a\", \"vertex\": 1.5}]}", "not a 0-based vertex index")]
        [TestCase(Header + "{\"vertex\": 1}]}", "L.json:2: landmark 1: \"name\" must be a non-empty string")]
        [TestCase(Header + "{\"name\": \"a\"", "L.json:2: not valid JSON")]
        public void BadLandmarkFilesNameTheLineAndTheLandmark(string text, string message)
        {
            var e = Assert.Throws<MarkerException>(() => LandmarkSet.Parse(text, "L.json"));
            Assert.That(e.Message, Does.Contain(message));
        }

        [Test]
        public void LandmarksOutsideTheTemplateAreRefused()
        {
            var set = new LandmarkSet(new[] { new Landmark("a", 0), new Landmark("b", 1), new Landmark("c", 10) });
            var e = Assert.Throws<MarkerException>(() => set.Validate(10, "L.json"));
            Assert.That(e.Message, Is.EqualTo("L.json: landmark 3 (\"c\"): vertex 10 is out of range (the template has 10 vertices, 0–9)"));
            Assert.Throws<MarkerException>(() => new LandmarkSet(new[] { new Landmark("a", 0) }).Validate(10, "L.json"));
        }

        [Test]
        public void TheIbug68NamesPairLeftWithRightAsTheMirrorTable()
        {
            var set = new LandmarkSet(Ibug68.Names.Select((n, i) => new Landmark(n, i)));
            var c = set.Counterparts();
            Assert.That(Ibug68.Names.Distinct().Count(), Is.EqualTo(68));
            // The 68-point order's own symmetry: jaw i ↔ 16 − i, eye corners 36 ↔ 45, mouth corners 48 ↔ 54; midline points have none.
            for (int i = 0; i <= 16; i++) Assert.That(c[i], Is.EqualTo(i == 8 ? -1 : 16 - i), Ibug68.Names[i]);
            Assert.That(c[36], Is.EqualTo(45));
            Assert.That(c[39], Is.EqualTo(42));
            Assert.That(c[48], Is.EqualTo(54));
            Assert.That(c[60], Is.EqualTo(64));
            foreach (int midline in new[] { 27, 28, 29, 30, 33, 51, 57, 62, 66 }) Assert.That(c[midline], Is.EqualTo(-1), Ibug68.Names[midline]);
            for (int i = 0; i < 68; i++) if (c[i] >= 0) Assert.That(c[c[i]], Is.EqualTo(i));
        }

        [Test]
        public void SuggestedMarkersCarryAConfidenceThatPlainReadersIgnore()
        {
            var set = new MarkerSet(new[] { new MarkerPair(1, 2, "nose_tip", 0.8125), new MarkerPair(3, 4) });
            var json = set.ToJson();
            Assert.That(json, Does.Contain("\"confidence\": 0.8125"));
            var back = MarkerSet.Parse(json, "M.json");
            Assert.That(back.Pairs[0].Confidence, Is.EqualTo(0.8125));
            Assert.That(back.Pairs[1].Confidence, Is.Null);
            Assert.That(MarkerSet.Parse(set.ToJson(), "M.json").ToJson(), Is.EqualTo(json));
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(
                "{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [\n{\"source\": 1, \"target\": 2, \"confidence\": 2}]}", "M.json"));
            Assert.That(e.Message, Is.EqualTo("M.json:2: pair 1: \"confidence\" must be a number from 0 to 1"));
        }
    }
}
