using System.IO;
using System.Linq;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>Outputs that collide, folders that cannot be made, and runs that fail early: each is
    /// refused with a sentence before any work, and leaves nothing behind.</summary>
    public class OutputSafetyTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        static string[] Generate(string input, params string[] extra) => new[]
        {
            "generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
            "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--quiet",
        }.Concat(extra).ToArray();

        static string Sample(TempFolder temp)
        {
            var input = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(input);
            return input;
        }

        [Test]
        public void APreviewOntoAnExpressionsObjIsRefused()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var output = temp.File("out");
                var (code, _, error) = Run(Generate(input, "--out", output, "--preview", Path.Combine(output, "anger.obj")));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("--preview").And.Contain("--out").And.Contain("same file"));
                Assert.That(Directory.Exists(output), Is.False, "nothing written, not even the folder");
            }
        }

        [Test]
        public void TwoOutputOptionsOnOneFileAreRefused()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var same = temp.File("result.json");
                var (code, _, error) = Run(Generate(input, "--out", temp.File("out"), "--report", same, "--gltf", same));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("--report").And.Contain("--gltf"));
                Assert.That(File.Exists(same), Is.False);

                // A file that another output needs as its folder.
                (code, _, error) = Run(Generate(input, "--out", temp.File("out2"), "--report", temp.File("out2")));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("--report").And.Contain("inside it"));
            }
        }

        [Test]
        public void CorrespondWithItsMapAsItsReportIsRefused()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var markers = temp.File("markers.json");
                File.WriteAllText(markers, "{\"format\": \"expression-basis-markers\", \"version\": 1, \"pairs\": [{\"source\": 0, \"target\": 0}, {\"source\": 1, \"target\": 1}, {\"source\": 2, \"target\": 2}, {\"source\": 3, \"target\": 3}]}");
                var map = temp.File("map.json");
                var (code, _, error) = Run("correspond", "--source-neutral", Path.Combine(input, "source_neutral.obj"), "--target-neutral", Path.Combine(input, "target_neutral.obj"),
                                           "--markers", markers, "--out", map, "--report", map);
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("--out").And.Contain("--report"));
                Assert.That(File.Exists(map), Is.False);
            }
        }

        [Test]
        public void AnOutputFolderUnderAFileIsAUsageErrorThatSaysSo()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var aFile = temp.File("a-file");
                File.WriteAllText(aFile, "x");
                var (code, _, error) = Run(Generate(input, "--out", Path.Combine(aFile, "sub")));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain(aFile).And.Contain("is a file"));
                Assert.That(error, Does.Not.Contain("   at "), "a sentence, not a stack trace");
            }
        }

        [Test]
        public void AnOutputFolderWhereNoFolderCanBeMadeIsAUsageError()
        {
            if (!Directory.Exists("/proc/self")) Assert.Ignore("needs Linux's /proc, where no folder can be made");
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var (code, _, error) = Run(Generate(input, "--out", "/proc/expression-basis-test/out"));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("/proc").And.Contain("cannot"));
            }
        }

        [Test]
        public void ARunThatFailsOnItsInputLeavesNoOutputFolder()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                File.WriteAllText(Path.Combine(input, "target_neutral.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n");
                var output = temp.File("out");
                var (code, _, error) = Run(Generate(input, "--out", output));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput), error);
                Assert.That(error, Does.Contain("target_neutral.obj:4"));
                Assert.That(Directory.Exists(output), Is.False, "the --out folder is made only when there is something to write");
            }
        }

        [Test]
        public void TheSummaryLineSaysHowManyVerticesWerePinned()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var (code, output, error) = Run(Generate(input, "--out", temp.File("out")));
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                var summary = output.Split('\n').First(l => l.StartsWith("wrote "));
                Assert.That(summary, Does.Match(@"\(\d+ of \d+ vertices pinned, \d+ anchors"));
            }
        }

        [Test]
        public void AShapeThatMovesTheWholeHeadIsWarnedAboutByName()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                // A whole-head identity file taken from a folder: the target's proportions on the source's topology.
                File.Copy(Path.Combine(input, "target_neutral.obj"), Path.Combine(input, "source_expressions", "identity_wide.obj"));
                var (code, output, error) = Run(Generate(input, "--out", temp.File("out"), "--report", temp.File("report.json")));
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.Contain("warning:").And.Contain("identity_wide"));
                Assert.That(output, Does.Contain("1 warning"));
                var report = File.ReadAllText(temp.File("report.json"));
                int warnings = report.IndexOf("\"warnings\"", System.StringComparison.Ordinal);
                Assert.That(warnings, Is.GreaterThan(0), "the report has a warnings list");
                var list = report.Substring(warnings, report.IndexOf(']', warnings) - warnings);
                Assert.That(list, Does.Contain("identity_wide"), "the report lists the warning");
            }
        }

        [Test]
        public void ALaterRunRemovesTheTemporariesAKilledRunLeftAndNothingElse()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var output = temp.File("out");
                Directory.CreateDirectory(output);
                // What kill -9 during the write phase leaves: hidden temporaries of our naming.
                var stale = Path.Combine(output, ".anger.obj.0a1b2c3d.tmp");
                var foreign = Path.Combine(output, ".anger.obj.notours.tmp");
                var user = Path.Combine(output, "notes.tmp");
                foreach (var f in new[] { stale, foreign, user })
                {
                    File.WriteAllText(f, "half");
                    File.SetLastWriteTimeUtc(f, System.DateTime.UtcNow.AddHours(-1));
                }
                var (code, _, error) = Run(Generate(input, "--out", output));
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(File.Exists(stale), Is.False, "our stale temporary is removed");
                Assert.That(File.Exists(foreign) && File.Exists(user), Is.True, "files of other naming are left alone");
            }
        }

        [Test]
        public void MarkersAndAMapTogetherAreAUsageError()
        {
            using (var temp = new TempFolder())
            {
                var input = Sample(temp);
                var json = temp.File("m.json");
                File.WriteAllText(json, "{}");
                var (code, _, error) = Run(Generate(input, "--out", temp.File("out"), "--markers", json, "--map", json));
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("--markers or --map, not both"));
                Assert.That(Directory.Exists(temp.File("out")), Is.False);
            }
        }
    }
}
