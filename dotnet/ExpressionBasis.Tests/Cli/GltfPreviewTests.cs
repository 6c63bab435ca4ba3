using System.IO;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Cli
{
    /// <summary>`gltf-preview`: our glTF read back by SharpGLTF and drawn; bad input refused by name.</summary>
    public class GltfPreviewTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = global::ExpressionBasis.Cli.Program.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        [Test]
        public void DrawsTheMorphTargetsAsAnIndependentReaderReadsThem()
        {
            using (var temp = new TempFolder())
            {
                var sample = Path.Combine(temp.Path, "sample");
                Samples.SampleHeadFiles.Write(sample);
                var gltf = Path.Combine(temp.Path, "out.gltf");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(sample, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(sample, "source_expressions"), "--target-neutral", Path.Combine(sample, "target_neutral.obj"),
                    "--out", Path.Combine(temp.Path, "shapes"), "--gltf", gltf, "--quiet");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                var png = Path.Combine(temp.Path, "preview.png");
                var names = string.Join(",", new DirectoryInfo(Path.Combine(sample, "source_expressions")).GetFiles("*.obj")[0].Name.Replace(".obj", ""));
                (code, _, error) = Run("gltf-preview", gltf, "--out", png, "--shapes", names);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                var bytes = File.ReadAllBytes(png);
                Assert.That(bytes.Length, Is.GreaterThan(1000));
                Assert.That(bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G', "a PNG");

                (code, _, error) = Run("gltf-preview", gltf, "--out", png, "--shapes", "noSuchShape");
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain(gltf).And.Contain("noSuchShape"));
                (code, _, error) = Run("gltf-preview", gltf, "--out", gltf);
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain("overwrite the input"));
                var notGltf = Path.Combine(temp.Path, "not.gltf");
                File.WriteAllText(notGltf, "{\"hello\": 1}");
                (code, _, error) = Run("gltf-preview", notGltf, "--out", png);
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain(notGltf).And.Contain("not a valid glTF file"));
            }
        }
    }
}
