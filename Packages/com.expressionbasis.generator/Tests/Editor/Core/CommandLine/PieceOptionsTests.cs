using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;
using System.Collections.Generic;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`--require-all-pieces` and `--unmatched-pieces`, and what the log and report say
    /// about the pieces, through the command line's own entry point.</summary>
    public class PieceOptionsTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        [Test]
        public void ThePieceOptionsReachTheRequest()
        {
            var o = Pipeline.CommandLine.ParseGenerate(new[] { "--source-neutral", "s.obj", "--source-shapes", "a.obj", "--target-neutral", "t.obj" });
            Assert.That(o.RequireAllPieces, Is.False);
            Assert.That(o.UnmatchedPieces, Is.EqualTo(UnmatchedPieceMotion.Stay));
            o = Pipeline.CommandLine.ParseGenerate(new[] { "--require-all-pieces", "--unmatched-pieces", "follow", "--source-neutral", "s.obj" });
            Assert.That(o.RequireAllPieces, Is.True);
            Assert.That(o.UnmatchedPieces, Is.EqualTo(UnmatchedPieceMotion.Follow));
            Assert.That(Pipeline.CommandLine.ParseGenerate(new[] { "--unmatched-pieces", "stay" }).UnmatchedPieces, Is.EqualTo(UnmatchedPieceMotion.Stay));
            using (var temp = new TempFolder())
            {
                File.WriteAllText(temp.File("a.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
                o.SourceShapes.Add(temp.File("a.obj"));
                o.TargetNeutral = "t.obj";
                var q = GenerateCommand.Request(o);
                Assert.That(q.Correspondence.RequireAllPieces, Is.True);
                Assert.That(q.Transfer.UnmatchedPieces, Is.EqualTo(UnmatchedPieceMotion.Follow));
                Assert.That(GenerateJob.CorrespondenceOptionsOf(q).RequireAllPieces, Is.True);
            }
        }

        [Test]
        public void AnUnknownUnmatchedPieceMotionIsAUsageError()
        {
            var (code, _, error) = Run("generate", "--unmatched-pieces", "wobble", "--source-neutral", "s.obj");
            Assert.That(code, Is.EqualTo(ExitCode.Usage));
            Assert.That(error, Does.Contain("--unmatched-pieces 'wobble' is not stay or follow"));
            Assert.That(Run("generate", "--help").output, Does.Contain("--require-all-pieces").And.Contain("--unmatched-pieces"));
        }

        /// <summary>The sample's source neutral with OBJ groups and materials (head, eyes), the
        /// other-tessellation head as the target, and markers on the head only.</summary>
        static (string source, string shapes, string target, string markers) Inputs(TempFolder temp)
        {
            var folder = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(folder);
            var source = Procedural.SourceNeutral();
            var text = new StringBuilder();
            foreach (var p in source.Positions) text.AppendLine(System.FormattableString.Invariant($"v {p.X:R} {p.Y:R} {p.Z:R}"));
            int headVertices = 2 + 47 * 64;
            var faces = SubMesh.Faces(source);
            text.AppendLine("g head").AppendLine("usemtl skin");
            foreach (var f in faces.Where(f => f[0] < headVertices)) text.AppendLine("f " + string.Join(" ", f.Select(v => (v + 1).ToString(CultureInfo.InvariantCulture))));
            text.AppendLine("g eyes").AppendLine("usemtl eye");
            foreach (var f in faces.Where(f => f[0] >= headVertices)) text.AppendLine("f " + string.Join(" ", f.Select(v => (v + 1).ToString(CultureInfo.InvariantCulture))));
            var sourcePath = Path.Combine(folder, "grouped_neutral.obj");
            File.WriteAllText(sourcePath, text.ToString());
            var target = SampleHead.Neutral(Procedural.OtherTessellation, "other");
            var targetPath = Path.Combine(folder, "other_neutral.obj");
            File.WriteAllText(targetPath, MeshToString.Write(target, target.Positions));
            var markersPath = Path.Combine(folder, "markers.json");
            File.WriteAllText(markersPath, new MarkerSet(Procedural.OtherTessellationMarkers().Pairs.Take(56)).ToJson());
            return (sourcePath, Path.Combine(folder, "source_expressions"), targetPath, markersPath);
        }

        [Test]
        public void PiecesWithoutAMarkerAreLeftOutAndTheLogAndReportSaySo()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--report", report);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.Contain("source pieces: transferred 1 (vertices 0–3009: head (skin)), left out (no marker) 2 (2 pieces, vertices 3010–3301: eyes (eye))"));
                Assert.That(error, Does.Contain("target pieces: matched 1 (vertices 0–2185), without a counterpart, held at the neutral 2 (2 pieces, vertices 2186–2357)"));
                var json = (Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(report), out _);
                var pieces = (Dictionary<string, object>)json["pieces"];
                var sourcePieces = ((List<object>)pieces["source"]).Cast<Dictionary<string, object>>().ToList();
                Assert.That(sourcePieces.Select(p => (bool)p["transferred"]), Is.EqualTo(new[] { true, false, false }));
                Assert.That(sourcePieces.Select(p => (string)p["vertices"]), Is.EqualTo(new[] { "0–3009", "3010–3155", "3156–3301" }));
                Assert.That(((List<object>)sourcePieces[1]["materials"]).Cast<string>(), Is.EqualTo(new[] { "eye" }));
                Assert.That(((List<object>)sourcePieces[0]["groups"]).Cast<string>(), Is.EqualTo(new[] { "head" }));
                var targetPieces = ((List<object>)pieces["target"]).Cast<Dictionary<string, object>>().ToList();
                Assert.That(targetPieces.Select(p => (string)p["motion"]), Is.EqualTo(new[] { "transferred", "stay", "stay" }));
                var solve = (Dictionary<string, object>)json["solve"];
                Assert.That((double)solve["unmatchedVertices"], Is.EqualTo(2 * (2 + 7 * 12)));

                // The eyes of the output are the target's own, still.
                var neutral = ObjMesh.Read(target);
                var surprise = ObjMesh.Read(Path.Combine(temp.File("out"), "surprise.obj"));
                for (int v = 2186; v < neutral.VertexCount; v++) Assert.That(surprise.Positions[v], Is.EqualTo(neutral.Positions[v]));
            }
        }

        [Test]
        public void WithFollowTheTargetsEyesTurnWithTheHead()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--report", report, "--unmatched-pieces", "follow");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.Contain("without a counterpart, following the nearest transferred surface rigidly 2"));
                Assert.That(File.ReadAllText(report), Does.Contain("\"motion\": \"follow\""));
                var neutral = ObjMesh.Read(target);
                var surprise = ObjMesh.Read(Path.Combine(temp.File("out"), "surprise.obj"));
                // Rigid: distances within each eye are kept.
                for (int v = 2187; v < 2186 + 86; v++)
                    Assert.That((surprise.Positions[v] - surprise.Positions[2186]).Length,
                                Is.EqualTo((neutral.Positions[v] - neutral.Positions[2186]).Length).Within(1e-9));
            }
        }

        [Test]
        public void AnEyeClickedOntoSkinIsWarnedAbout()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                // Each source eye's pupil and back onto the target head's vertex nearest to it: skin.
                var s = ObjMesh.Read(source);
                var t = ObjMesh.Read(target);
                var set = MarkerSet.Read(markers);
                foreach (int v in new[] { 3010, 3155, 3156, 3301 })
                {
                    int nearest = Enumerable.Range(0, 2186).Where(u => set.Pairs.All(p => p.Target != u))
                                            .OrderBy(u => (t.Positions[u] - s.Positions[v]).LengthSquared).First();
                    set.Pairs.Add(new MarkerPair(v, nearest));
                }
                File.WriteAllText(markers, set.ToJson());
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--report", report, "--quiet");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                const string warning = "markers put 2 small source pieces (2 pieces, vertices 3010–3301: eyes (eye); pairs 57, 58, 59, 60) " +
                                       "onto the target piece (vertices 0–2185) that the source's (vertices 0–3009) is marked onto: " +
                                       "a tooth, an eyeball or a lash clicked onto skin gives the skin its motion";
                Assert.That(error, Does.Contain("warning: " + warning));
                Assert.That(File.ReadAllText(report), Does.Contain(warning));
            }
        }

        [Test]
        public void RequireAllPiecesRefusesAsBeforeWithTheOldMessage()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--require-all-pieces");
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain($"{markers}: 56 markers for a source of 3 connected pieces: 2 piece(s) have none (for example the pieces of source vertices 3010, 3156); " +
                                                "every piece needs at least one marker, or transfer only the pieces that have one"));
                Assert.That(Directory.Exists(temp.File("out")), Is.False, "nothing written");
                (code, _, error) = Run("correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers,
                                       "--out", temp.File("map.json"), "--require-all-pieces");
                Assert.That(code, Is.EqualTo(ExitCode.BadInput), error);
                Assert.That(error, Does.Contain("2 piece(s) have none"));
            }
        }
    }
}
