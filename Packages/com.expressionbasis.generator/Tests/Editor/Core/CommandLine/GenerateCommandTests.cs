using System;
using System.IO;
using System.Linq;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`expression-basis generate` through the same entry point the program calls.</summary>
    public class GenerateCommandTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        static string WriteSample(TempFolder temp)
        {
            var folder = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(folder);
            return folder;
        }

        [Test]
        public void NoArgumentsRunsTheBuiltInSampleAndSaysWhere()
        {
            using (var temp = new TempFolder())
            {
                var previous = Directory.GetCurrentDirectory();
                try
                {
                    Directory.SetCurrentDirectory(temp.Path);
                    var (code, output, error) = Run("generate");
                    Assert.That(code, Is.EqualTo(ExitCode.Success));
                    var outFolder = Path.Combine(temp.Path, "expression-basis-sample", "output");
                    Assert.That(output, Does.Contain(outFolder));
                    var written = Directory.GetFiles(outFolder, "*.obj").Select(Path.GetFileNameWithoutExtension).OrderBy(n => n).ToArray();
                    Assert.That(written, Is.EqualTo(Samples.SampleFace.ExpressionNames.OrderBy(n => n).ToArray()));
                    var target = ObjMesh.Read(Path.Combine(temp.Path, "expression-basis-sample", "input", "target_neutral.obj"));
                    Assert.That(target.VertexCount, Is.InRange(2000, 9999), "a few thousand vertices");
                    var happy = ObjMesh.Read(Path.Combine(outFolder, "happiness.obj"));
                    Assert.That(happy.FaceStart, Is.EqualTo(target.FaceStart), "quads stay quads");
                    Assert.That(File.ReadAllText(Path.Combine(temp.Path, "expression-basis-sample", "report.json")), Does.Contain("\"happiness\""));
                    Assert.That(File.Exists(Path.Combine(temp.Path, "expression-basis-sample", "contact_sheet.png")));
                    // The same expressions onto the face of another tessellation, through the sample's markers.
                    var other = Path.Combine(temp.Path, "expression-basis-sample", "other_topology");
                    var otherTarget = ObjMesh.Read(Path.Combine(temp.Path, "expression-basis-sample", "input", Samples.SampleFiles.OtherTargetNeutral));
                    Assert.That(otherTarget.VertexCount, Is.Not.EqualTo(target.VertexCount));
                    var otherWritten = Directory.GetFiles(Path.Combine(other, "output"), "*.obj").Select(Path.GetFileNameWithoutExtension).OrderBy(n => n).ToArray();
                    Assert.That(otherWritten, Is.EqualTo(written));
                    Assert.That(File.Exists(Path.Combine(other, "contact_sheet.png")));
                    // And through markers suggested from the template's landmarks, with no clicks:
                    // close to the transfer through the sample's own markers.
                    var suggested = Path.Combine(temp.Path, "expression-basis-sample", "other_topology_suggested");
                    var markers = ExpressionBasis.Correspondence.MarkerSet.Read(Path.Combine(suggested, "suggested_markers.json"));
                    Assert.That(markers.Pairs.Count, Is.GreaterThanOrEqualTo(20));
                    Assert.That(File.Exists(Path.Combine(suggested, "contact_sheet.png")));
                    double sum = 0;
                    foreach (var name in written)
                    {
                        var a = ObjMesh.Read(Path.Combine(other, "output", name + ".obj")).Positions;
                        var b = ObjMesh.Read(Path.Combine(suggested, "output", name + ".obj")).Positions;
                        double largest = a.Select((p, v) => (p - otherTarget.Positions[v]).Length).Max();
                        sum += a.Select((p, v) => (p - b[v]).Length).Average() / largest;
                    }
                    TestContext.WriteLine($"suggested against the sample's markers: mean difference {100 * sum / written.Length:F2}% of each shape's largest displacement");
                    Assert.That(sum / written.Length, Is.LessThan(0.03));
                    Assert.That(error, Does.Not.Contain("markers do not fit"));
                    Assert.That(error, Does.Not.Contain("warning:"), "a first run shows no warnings");
                }
                finally
                {
                    Directory.SetCurrentDirectory(previous);
                }
            }
        }

        [Test]
        public void HelpIsThereForGenerate()
        {
            var (code, output, _) = Run("generate", "--help");
            Assert.That(code, Is.EqualTo(0));
            Assert.That(output, Does.Contain("--source-neutral").And.Contain("--no-pin").And.Contain("--report"));
        }

        [Test]
        public void UnknownOptionIsAUsageError()
        {
            var (code, _, error) = Run("generate", "--sorce-neutral", "a.obj");
            Assert.That(code, Is.EqualTo(ExitCode.Usage));
            Assert.That(error, Does.Contain("--sorce-neutral"));
        }

        [Test]
        public void UnknownCommandIsAUsageError()
        {
            Assert.That(Run("transmogrify").code, Is.EqualTo(ExitCode.Usage));
        }

        [Test]
        public void FolderGlobAndFileFormsOfSourceShapesAgree()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var shapes = Path.Combine(input, "source_expressions");
                foreach (var (form, args) in new[]
                {
                    ("folder", new[] { shapes }),
                    ("glob", new[] { Path.Combine(shapes, "*.obj") }),
                    ("files", Directory.GetFiles(shapes, "*.obj")),
                })
                {
                    var outDir = temp.File("out-" + form);
                    var all = new[] { "generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                                      "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", outDir, "--quiet", "--source-shapes" }
                              .Concat(args).ToArray();
                    var (code, _, error) = Run(all);
                    Assert.That(code, Is.EqualTo(0), form + ": " + error);
                    Assert.That(Directory.GetFiles(outDir, "*.obj").Length, Is.EqualTo(6), form);
                }
                Assert.That(File.ReadAllText(temp.File("out-glob/anger.obj")), Is.EqualTo(File.ReadAllText(temp.File("out-folder/anger.obj"))));
            }
        }

        [Test]
        public void ShapeWithAnotherVertexCountNamesTheFileAndBothCounts()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var bad = temp.File("small.obj");
                File.WriteAllText(bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", bad, "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", temp.File("out"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                int n = ObjMesh.Read(Path.Combine(input, "source_neutral.obj")).VertexCount;
                Assert.That(error, Does.Contain("small.obj").And.Contain(" 3 vertices").And.Contain(n.ToString()));
                Assert.That(Directory.Exists(temp.File("out")) ? Directory.GetFiles(temp.File("out")).Length : 0, Is.EqualTo(0), "nothing written");
            }
        }

        [Test]
        public void TargetOfAnotherVertexCountSaysACorrespondenceIsNeeded()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var small = temp.File("target.obj");
                File.WriteAllText(small, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", small, "--out", temp.File("out"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("--markers"));
            }
        }

        [Test]
        public void MalformedInputExitsWithCode3AndFileAndLine()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var bad = temp.File("broken.obj");
                File.WriteAllText(bad, "v 0 0 0\nv 1 0 0\nv 0 1,5 0\nf 1 2 3\n");
                var (code, _, error) = Run("generate", "--source-neutral", bad, "--source-shapes", Path.Combine(input, "source_expressions"),
                    "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", temp.File("out"));
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("broken.obj:3:"));
            }
        }

        [Test]
        public void AnOutputThatWouldOverwriteAnInputIsRefused()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var shapes = Path.Combine(input, "source_expressions");
                var before = File.ReadAllText(Path.Combine(shapes, "anger.obj"));
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", shapes, "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", shapes);
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain("overwrite"));
                Assert.That(File.ReadAllText(Path.Combine(shapes, "anger.obj")), Is.EqualTo(before));
            }
        }

        [Test]
        public void AnInputReachedThroughALinkedFolderIsNotOverwritten()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var shapes = Path.Combine(input, "source_expressions");
                var link = temp.File("link");
                // Directory.CreateSymbolicLink is .NET 6+; Unity's Mono lacks it, so call it if it is there.
                var create = typeof(Directory).GetMethod("CreateSymbolicLink", new[] { typeof(string), typeof(string) });
                if (create == null) Assert.Ignore("this runtime cannot make a symbolic link");
                try { create.Invoke(null, new object[] { link, shapes }); }
                catch (System.Reflection.TargetInvocationException e) when (e.InnerException is IOException || e.InnerException is UnauthorizedAccessException || e.InnerException is PlatformNotSupportedException)
                {
                    Assert.Ignore("this file system cannot make a symbolic link: " + e.InnerException.Message);
                }
                var before = File.ReadAllText(Path.Combine(shapes, "anger.obj"));
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", shapes, "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", link);
                Assert.That(code, Is.EqualTo(ExitCode.Usage), error);
                Assert.That(error, Does.Contain("through a link"));
                Assert.That(File.ReadAllText(Path.Combine(shapes, "anger.obj")), Is.EqualTo(before));
                Assert.That(Directory.GetFiles(shapes, ".expression-basis-probe*"), Is.Empty, "the probe is removed");
            }
        }

        [Test]
        public void UnwritableOutputsAreRefusedBeforeAnyWork()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                string[] Args(params string[] extra) => new[] { "generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", Path.Combine(input, "target_neutral.obj") }
                    .Concat(extra).ToArray();
                var aFile = temp.File("a-file");
                File.WriteAllText(aFile, "x");
                var r1 = Run(Args("--out", aFile));
                Assert.That(r1.code, Is.EqualTo(ExitCode.Usage));
                Assert.That(r1.error, Does.Contain("--out").And.Contain("is a file"));

                var outDir = temp.File("out");
                Directory.CreateDirectory(Path.Combine(outDir, "anger.obj"));
                var r2 = Run(Args("--out", outDir));
                Assert.That(r2.code, Is.EqualTo(ExitCode.Usage));
                Assert.That(r2.error, Does.Contain("anger.obj").And.Contain("is a folder"));
                Assert.That(Directory.GetFiles(outDir), Is.Empty, "nothing written before the refusal");

                var r3 = Run(Args("--out", temp.File("out2"), "--report", temp.File("out2")));
                Assert.That(r3.code, Is.EqualTo(ExitCode.Usage));
            }
        }

        [Test]
        public void AFolderGivenAsTheNeutralIsAUsageErrorThatSaysSo()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var (code, _, error) = Run("generate", "--source-neutral", input, "--source-shapes", Path.Combine(input, "source_expressions"),
                    "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", temp.File("out"));
                Assert.That(code, Is.EqualTo(ExitCode.Usage));
                Assert.That(error, Does.Contain("is a folder, not a file"));
            }
        }

        [Test]
        public void OneCoreAndAllCoresWriteTheSameBytes()
        {
            // Each right-hand side is solved alone from the shared factor, so the result does not
            // depend on how the columns are spread over the cores.
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                foreach (var threads in new[] { "1", "0" })
                    Assert.That(Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"), "--source-shapes", Path.Combine(input, "source_expressions"),
                        "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", temp.File("out" + threads), "--threads", threads, "--quiet").code, Is.EqualTo(0));
                foreach (var name in Samples.SampleHead.ExpressionNames)
                    Assert.That(File.ReadAllBytes(temp.File($"out1/{name}.obj")), Is.EqualTo(File.ReadAllBytes(temp.File($"out0/{name}.obj"))), name);
            }
        }

        [Test]
        public void AGlobTakesOnlyObjFiles()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var shapes = Path.Combine(input, "source_expressions");
                File.WriteAllText(Path.Combine(shapes, "materials.mtl"), "newmtl skin\n");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(shapes, "*"), "--target-neutral", Path.Combine(input, "target_neutral.obj"), "--out", temp.File("out"), "--quiet");
                Assert.That(code, Is.EqualTo(0), error);
                Assert.That(Directory.GetFiles(temp.File("out")).Length, Is.EqualTo(6));
            }
        }

        [Test]
        public void ReportGivesPerShapeFiguresAndPhaseTimes()
        {
            using (var temp = new TempFolder())
            {
                var input = WriteSample(temp);
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", Path.Combine(input, "target_neutral.obj"),
                    "--out", temp.File("out"), "--report", report, "--quiet");
                Assert.That(code, Is.EqualTo(0), error);
                var json = File.ReadAllText(report);
                foreach (var key in new[] { "maxDisplacement", "meanDisplacement", "gradientResidual", "alignment", "factorization", "solve", "read", "write" })
                    Assert.That(json, Does.Contain("\"" + key + "\""));
                Assert.That(json, Does.Not.Contain("NaN"));
                Assert.That(Directory.GetFiles(temp.Path, "*.tmp", SearchOption.AllDirectories), Is.Empty, "no temporary files left");
            }
        }
    }
}
