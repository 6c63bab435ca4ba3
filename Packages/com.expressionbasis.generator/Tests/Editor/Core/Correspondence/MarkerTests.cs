using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>The marker file format and every kind of bad marker.</summary>
    public class MarkerTests
    {
        static readonly ObjMesh Source = Procedural.SourceNeutral();

        static MarkerSet Good() => new MarkerSet(new[]
        {
            new MarkerPair(100, 100, "a"), new MarkerPair(900, 900), new MarkerPair(2000, 2000, "nose \"tip\""),
            new MarkerPair(3010, 3010), new MarkerPair(3156, 3156),
        });

        static void Check(MarkerSet m, ObjMesh target = null, bool requireAllPieces = false)
        {
            target ??= Source;
            MeshCorrespondence.Validate(Source.Positions, Source.Triangles, target.Positions, target.Triangles, m, "m.json", requireAllPieces);
        }

        [Test]
        public void FileRoundTripsWithNames()
        {
            var m = Good();
            var back = MarkerSet.Parse(m.ToJson(), "m.json");
            Assert.That(back.Pairs.Select(p => (p.Source, p.Target, p.Name)), Is.EqualTo(m.Pairs.Select(p => (p.Source, p.Target, p.Name))));
            Assert.That(m.ToJson(), Does.Contain("\"format\": \"expression-basis-markers\"").And.Contain("\"version\": 1"));
        }

        [Test]
        public void ReadsTheDocumentedFormat()
        {
            var m = MarkerSet.Parse("{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [{\"source\": 123, \"target\": 456}, {\"source\": 7, \"target\": 8, \"name\": \"chin\"}]}", "m.json");
            Assert.That(m.Pairs.Count, Is.EqualTo(2));
            Assert.That(m.Pairs[0].Source, Is.EqualTo(123));
            Assert.That(m.Pairs[1].Name, Is.EqualTo("chin"));
        }

        [TestCase("{\"format\": \"other\", \"version\": 1, \"pairs\": []}", 1, "format")]
        [TestCase("{\"format\": \"expression-basis-markers\", \"version\": 2, \"pairs\": []}", 1, "version 2")]
        [TestCase("{\"format\": \"expression-basis-markers\", \"version\": 1,\n \"pairs\": [\n{\"source\": 1, \"target\": 2},\n{\"source\": -4, \"target\": 2}]}", 4, "pair 2")]
        [TestCase("{\"format\": \"expression-basis-markers\", \"version\": 1,\n \"pairs\": [\n{\"source\": 1.5, \"target\": 2}]}", 3, "pair 1")]
        [TestCase("{\"format\": \"expression-basis-markers\", \"version\": 1,\n \"pairs\": [\n{\"target\": 2}]}", 3, "\"source\"")]
        [TestCase("{\"format\": \"expression-basis-markers\",\n \"version\": 1, \"pairs\": [,]}", 2, "JSON")]
        public void MalformedFilesNameTheLine(string json, int line, string fragment)
        {
            var e = Assert.Throws<MarkerException>(() => MarkerSet.Parse(json, "m.json"));
            Assert.That(e.Line, Is.EqualTo(line), e.Message);
            Assert.That(e.Message, Does.StartWith($"m.json:{line}:").And.Contain(fragment));
        }

        [Test]
        public void OutOfRangeIndicesAreReportedByPairNumber()
        {
            var m = Good();
            m.Pairs.Add(new MarkerPair(99999, 5));
            m.Pairs.Add(new MarkerPair(5, 88888));
            var e = Assert.Throws<MarkerException>(() => Check(m));
            Assert.That(e.Message, Does.Contain("pair 6").And.Contain("source vertex 99999").And.Contain("pair 7").And.Contain("target vertex 88888"));
        }

        [Test]
        public void DuplicatesAreReportedWithTheEarlierPair()
        {
            var m = Good();
            m.Pairs.Add(new MarkerPair(900, 901));
            m.Pairs.Add(new MarkerPair(902, 100));
            var e = Assert.Throws<MarkerException>(() => Check(m));
            Assert.That(e.Message, Does.Contain("pair 6: source vertex 900 is already used by pair 2"));
            Assert.That(e.Message, Does.Contain("pair 7").And.Contain("target vertex 100 is already used by pair 1"));
        }

        [Test]
        public void TooFewMarkersToAlign()
        {
            var e = Assert.Throws<MarkerException>(() => Check(new MarkerSet(new[] { new MarkerPair(1, 1), new MarkerPair(2, 2) })));
            Assert.That(e.Message, Does.Contain("at least 3"));
        }

        [Test]
        public void APieceWithoutAMarkerIsNamedWhenEveryPieceIsRequired()
        {
            // The sample has three pieces (head, two eyes); markers only on the head.
            var m = new MarkerSet(new[] { new MarkerPair(100, 100), new MarkerPair(900, 900), new MarkerPair(2000, 2000) });
            var e = Assert.Throws<MarkerException>(() => Check(m, requireAllPieces: true));
            Assert.That(e.Message, Is.EqualTo(
                "m.json: 3 markers for a source of 3 connected pieces: 2 piece(s) have none (for example the pieces of source vertices 3010, 3156); " +
                "every piece needs at least one marker, or transfer only the pieces that have one"), "the message of the rule before pieces could be left out");
        }

        [Test]
        public void APieceWithoutAMarkerIsNoProblemByDefault()
        {
            // Without --require-all-pieces the eyes are left out of the transfer instead.
            var m = new MarkerSet(new[] { new MarkerPair(100, 100), new MarkerPair(900, 900), new MarkerPair(2000, 2000) });
            Assert.DoesNotThrow(() => Check(m));
            var marked = MeshCorrespondence.MarkedTriangles(Source.Positions, Source.Triangles, m);
            var piece = MeshAdjacency.Pieces(Source.VertexCount, Source.Triangles, null, out _);
            for (int t = 0; t < marked.Length; t++)
                Assert.That(marked[t], Is.EqualTo(piece[Source.Triangles[3 * t]] == 0), $"triangle {t}: only the head's are transferred");
        }

        [Test]
        public void MarkerOnADegenerateTriangleIsRefused()
        {
            var positions = Source.Positions.ToList();
            var faces = Enumerable.Range(0, Source.FaceCount).Select(f =>
                Enumerable.Range(Source.FaceStart[f], Source.FaceStart[f + 1] - Source.FaceStart[f]).Select(c => Source.CornerPosition[c]).ToArray()).ToList();
            int n = positions.Count;
            positions.Add(new Vec3(50, 0, 0));
            positions.Add(new Vec3(51, 0, 0));
            positions.Add(new Vec3(52, 0, 0)); // collinear: a zero-area triangle
            faces.Add(new[] { n, n + 1, n + 2 });
            var target = ObjMesh.FromFaces("t", positions, faces);
            var m = Good();
            m.Pairs.Add(new MarkerPair(7, n + 1));
            var e = Assert.Throws<MarkerException>(() => Check(m, target));
            Assert.That(e.Message, Does.Contain("pair 6: target vertex " + (n + 1)).And.Contain("degenerate"));
        }

        [Test]
        public void MarkersOnOneLineCannotAlign()
        {
            // Three vertices of one meridian of the head lie in a plane through the axis, not on a
            // line, so build a line: the same vertex thrice is caught as duplicates; use the poles
            // and the centre-line of the face instead via a synthetic strip.
            var (grid, faces) = Procedural.Grid(4, Vec3.Zero, 1);
            var mesh = ObjMesh.FromFaces("g", grid, faces);
            var m = new MarkerSet(new[] { new MarkerPair(0, 0), new MarkerPair(1, 1), new MarkerPair(2, 2) }); // one row: collinear
            var e = Assert.Throws<MarkerException>(() => MeshCorrespondence.Validate(mesh.Positions, mesh.Triangles, mesh.Positions, mesh.Triangles, m, "m.json"));
            Assert.That(e.Message, Does.Contain("one line"));
        }

        [Test]
        public void MutatedMarkerFilesReadOrFailWithTheFileName()
        {
            var valid = Good().ToJson();
            var random = new System.Random(99);
            const string alphabet = "{}[]\",:0123456789.-e ntrufalse\\\n";
            for (int iteration = 0; iteration < 3000; iteration++)
            {
                var sb = new System.Text.StringBuilder(valid);
                for (int e = 0; e < 1 + random.Next(3); e++)
                {
                    int at = random.Next(sb.Length);
                    if (random.Next(2) == 0) sb[at] = alphabet[random.Next(alphabet.Length)];
                    else sb.Remove(at, 1);
                }
                try { MarkerSet.Parse(sb.ToString(), "m.json"); }
                catch (MarkerException e) { Assert.That(e.Message, Does.StartWith("m.json")); }
            }
        }

        [Test]
        public void ReadNamesTheFile()
        {
            using (var temp = new TempFolder())
            {
                var path = temp.File("bad.json");
                File.WriteAllText(path, "{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [{\"source\": \"x\", \"target\": 1}]}");
                var e = Assert.Throws<MarkerException>(() => MarkerSet.Read(path));
                Assert.That(e.Message, Does.StartWith(path + ":1:"));
            }
        }
    }
}
