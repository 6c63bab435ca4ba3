using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`landmarks` and `suggest-markers` from the command line.</summary>
    public class SuggestMarkersCommandTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        [Test]
        public void LandmarksFromAnIctFolderAreNamedInTheIbug68Order()
        {
            using (var temp = new TempFolder())
            {
                File.WriteAllText(temp.File("vertex_indices.json"), "{\"idx_to_landmark_verts\": [" + string.Join(", ", Enumerable.Range(0, 68).Select(i => 10 * i)) + "]}");
                var (code, output, _) = Run("landmarks", "--from-ict", temp.Path, "--out", temp.File("L.json"));
                Assert.That(code, Is.EqualTo(ExitCode.Success));
                Assert.That(output, Does.Contain("wrote 68 landmarks"));
                var set = LandmarkSet.Read(temp.File("L.json"));
                Assert.That(set.Landmarks.Select(l => l.Name), Is.EqualTo(Ibug68.Names));
                Assert.That(set.Landmarks[36].Vertex, Is.EqualTo(360));
            }
        }

        [Test]
        public void LandmarksRefuseAFolderThatIsNotTheIctModel()
        {
            using (var temp = new TempFolder())
            {
                var (code, _, error) = Run("landmarks", "--from-ict", temp.Path, "--out", temp.File("L.json"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("no vertex_indices.json: not the ICT Face Model folder"));
                File.WriteAllText(temp.File("vertex_indices.json"), "{\"idx_to_landmark_verts\": [1, 2, 3]}");
                (code, _, error) = Run("landmarks", "--from-ict", temp.Path, "--out", temp.File("L.json"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("has 3 entries, not the 68"));
                Assert.That(File.Exists(temp.File("L.json")), Is.False);
                Assert.That(Run("landmarks").code, Is.EqualTo(ExitCode.Usage));
                Assert.That(Run("landmarks", "--out", temp.File("L.json")).code, Is.EqualTo(ExitCode.Usage));
            }
        }

        /// <summary>The sample head onto itself turned and in metres: markers named and with confidences, the pose on stderr.</summary>
        [Test]
        public void SuggestMarkersWritesNamedMarkersWithConfidences()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("input");
                Pipeline.CommandLine.WriteSample(input);
                var source = Path.Combine(input, "source_neutral.obj");
                var mesh = ObjMesh.Read(source, keepLayout: false);
                var target = temp.File("target.obj");
                AtomicFile.WriteAllText(target, MeshToString.Write(mesh, mesh.Positions.Select(p => 0.01 * new Geometry.Vec3(p.X, -p.Z, p.Y)).ToArray()));
                var landmarks = new LandmarkSet(new[] { 100, 900, 1700, 2500, 2900 }.Select((v, i) => new Landmark("point_" + i, v)));
                AtomicFile.WriteAllText(temp.File("L.json"), landmarks.ToJson());
                var (code, output, error) = Run("suggest-markers", "--source-neutral", source, "--landmarks", temp.File("L.json"), "--target-neutral", target,
                                                "--out", temp.File("M.json"), "--report", temp.File("R.json"));
                TestContext.WriteLine(error);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(output, Does.Contain("wrote 5 suggested markers"));
                Assert.That(error, Does.Contain("pose (automatic): scale 0.01").And.Contain("least confident first"));
                var m = MarkerSet.Read(temp.File("M.json"));
                Assert.That(m.Pairs.Select(p => p.Name), Is.EqualTo(landmarks.Landmarks.Select(l => l.Name)));
                Assert.That(m.Pairs.Select(p => p.Target), Is.EqualTo(m.Pairs.Select(p => p.Source)), "the same mesh: every landmark on its own vertex");
                Assert.That(m.Pairs.All(p => p.Confidence.HasValue));
                Assert.That(File.ReadAllText(temp.File("R.json")), Does.Contain("\"format\": \"expression-basis-suggestion-report\""));
            }
        }

        [Test]
        public void SuggestMarkersRefusesMissingOptionsAndTooFewClicks()
        {
            using (var temp = new TempFolder())
            {
                Assert.That(Run("suggest-markers").code, Is.EqualTo(ExitCode.Usage));
                var (code, _, error) = Run("suggest-markers", "--source-neutral", "a.obj", "--out", temp.File("M.json"));
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain("suggest-markers needs --source-neutral, --landmarks, --target-neutral and --out"));

                var input = temp.File("input");
                Pipeline.CommandLine.WriteSample(input);
                var source = Path.Combine(input, "source_neutral.obj");
                AtomicFile.WriteAllText(temp.File("L.json"), new LandmarkSet(new[] { new Landmark("a", 1), new Landmark("b", 2), new Landmark("c", 300) }).ToJson());
                AtomicFile.WriteAllText(temp.File("few.json"), new MarkerSet(new[] { new MarkerPair(1, 1), new MarkerPair(2, 2) }).ToJson());
                (code, _, error) = Run("suggest-markers", "--source-neutral", source, "--landmarks", temp.File("L.json"), "--target-neutral", source,
                                       "--out", temp.File("M.json"), "--markers", temp.File("few.json"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("few.json: 2 pairs: --markers takes 3 to 10 clicked pairs"));
                Assert.That(File.Exists(temp.File("M.json")), Is.False);
                (code, _, error) = Run("suggest-markers", "--source-neutral", source, "--landmarks", temp.File("L.json"), "--target-neutral", source,
                                       "--out", source);
                Assert.That(code, Is.EqualTo(ExitCode.Usage), "an input is never overwritten");
            }
        }
    }
}
