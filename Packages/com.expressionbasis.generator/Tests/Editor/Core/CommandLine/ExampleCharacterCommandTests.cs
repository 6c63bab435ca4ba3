using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`expression-basis example-character`: the walkthrough's stand-in character.</summary>
    public class ExampleCharacterCommandTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        [Test]
        public void WithoutArgumentsItPrintsItsUsageAndANotIctFolderIsAUsageError()
        {
            var (code, output, _) = Run("example-character");
            Assert.That(code, Is.EqualTo(ExitCode.Usage));
            Assert.That(output, Does.Contain("--ict").And.Contain("--out"));
            using (var temp = new TempFolder())
            {
                var (bad, _, error) = Run("example-character", "--ict", temp.Path, "--out", temp.File("out"));
                Assert.That(bad, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain("generic_neutral_mesh.obj"));
                Assert.That(Directory.Exists(temp.File("out")), Is.False, "nothing written");
            }
        }

        [Test]
        public void WritesACharacterOfOtherTopologyAndMarkersThatFitIt()
        {
            var ict = SharedData.IctOrIgnore();
            using (var temp = new TempFolder())
            {
                var (code, _, error) = Run("example-character", "--ict", ict, "--out", temp.Path);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                var character = ObjMesh.Read(temp.File("character.obj"));
                var template = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
                Assert.That(character.VertexCount, Is.LessThan(template.VertexCount));
                var markers = MarkerSet.Read(temp.File("markers.json"));
                Assert.That(markers.Pairs.Count, Is.EqualTo(68));
                // The pairs name the same points of the face: after their similarity the residual is small.
                var check = MarkerCheck.Run(template.Positions, character.Positions, markers, temp.File("markers.json"));
                Assert.That(check.Rms, Is.LessThan(MarkerCheck.WarnRms), "below the warning threshold");
                Assert.That(markers.Pairs.Count(p => p.Source != p.Target), Is.GreaterThan(60), "renumbered");
            }
        }
    }
}
