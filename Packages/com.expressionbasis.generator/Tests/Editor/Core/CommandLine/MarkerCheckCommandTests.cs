using System.Linq;
using System.IO;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Tests.Correspondence;
using NUnit.Framework;
using System.Collections.Generic;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`generate` and `correspond` with markers that do not fit: refused with exit 3 and
    /// the reason, or (--accept-markers, or a loose fit) used with a warning on stderr and in the report.</summary>
    public class MarkerCheckCommandTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        /// <summary>The sample's source and expressions, the synthetic target and its markers as files.</summary>
        static (string source, string shapes, string target) WriteInputs(TempFolder temp, SyntheticMarkerCase c)
        {
            var input = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(input);
            var target = Path.Combine(input, "other_target.obj");
            AtomicFile.WriteAllText(target, MeshToString.Write(c.Target, c.Target.Positions));
            return (Path.Combine(input, "source_neutral.obj"), Path.Combine(input, "source_expressions"), target);
        }

        static string WriteMarkers(TempFolder temp, string name, MarkerSet m)
        {
            var path = temp.File(name);
            AtomicFile.WriteAllText(path, m.ToJson());
            return path;
        }

        [Test]
        public void GenerateRefusesSwappedMarkersWithExit3AndWritesNothing()
        {
            var c = SyntheticMarkerCase.Build();
            using (var temp = new TempFolder())
            {
                var (source, shapes, target) = WriteInputs(temp, c);
                var markers = WriteMarkers(temp, "swapped.json", c.Swapped());
                var outFolder = temp.File("out");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", outFolder, "--report", temp.File("r.json"));
                TestContext.WriteLine(error);
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("error: " + markers + ": the markers do not fit the target"));
                Assert.That(error, Does.Contain("swapped left/right").And.Contain("Worst pairs: pair ").And.Contain("--accept-markers"));
                Assert.That(error, Does.Not.Contain("deforming the source"), "refused before the deformation");
                Assert.That(Directory.Exists(outFolder), Is.False);
                Assert.That(File.Exists(temp.File("r.json")), Is.False);
            }
        }

        [Test]
        public void GenerateWithAcceptMarkersUsesThemAndWarnsOnStderrAndInTheReport()
        {
            var c = SyntheticMarkerCase.Build();
            using (var temp = new TempFolder())
            {
                var (source, shapes, target) = WriteInputs(temp, c);
                var markers = WriteMarkers(temp, "one-based.json", c.OneBased());
                var report = temp.File("r.json");
                var (code, output, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                                "--markers", markers, "--out", temp.File("out"), "--report", report, "--accept-markers", "--quiet");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.StartWith("warning: " + markers + ": markers accepted (--accept-markers)"));
                Assert.That(error, Does.Contain("look 1-based"));
                // Markers this wrong can also put small source pieces onto the skin (a second warning).
                Assert.That(output, Does.Match(@"\d+ warnings? above"));
                var json = (Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(report), out _);
                var m = (Dictionary<string, object>)json["markers"];
                Assert.That((double)m["rmsResidual"], Is.GreaterThan(MarkerCheck.RefuseRms));
                Assert.That(m["status"], Is.EqualTo("accepted"));
                Assert.That((List<object>)m["worstPairs"], Has.Count.EqualTo(MarkerCheck.WorstCount));
                var worst = (Dictionary<string, object>)((List<object>)m["worstPairs"])[0];
                Assert.That(worst.Keys, Is.SupersetOf(new[] { "pair", "name", "source", "target", "residual" }));
                Assert.That(((List<object>)json["warnings"]).Cast<string>().Count(w => w.Contains("markers accepted (--accept-markers)")), Is.EqualTo(1));
            }
        }

        [Test]
        public void GenerateWarnsAboutALooseFitAndSucceeds()
        {
            var c = SyntheticMarkerCase.Build(stretchX: 1.4);
            using (var temp = new TempFolder())
            {
                var (source, shapes, target) = WriteInputs(temp, c);
                var markers = WriteMarkers(temp, "m.json", c.Good);
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--report", report);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.Contain("markers: residual after their similarity alignment"));
                Assert.That(error, Does.Contain("warning: " + markers + ": the markers fit the target loosely"));
                Assert.That(Regex(error, "warning: "), Is.EqualTo(1), "each warning once");
                var m = (Dictionary<string, object>)((Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(report), out _))["markers"];
                Assert.That(m["status"], Is.EqualTo("loose"));
            }
        }

        [Test]
        public void GoodMarkersGiveNoWarningAndTheirResidualInTheReport()
        {
            var c = SyntheticMarkerCase.Build();
            using (var temp = new TempFolder())
            {
                var (source, shapes, target) = WriteInputs(temp, c);
                var markers = WriteMarkers(temp, "m.json", c.Good);
                var report = temp.File("r.json");
                var (code, _, error) = Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                                           "--markers", markers, "--out", temp.File("out"), "--report", report);
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.Not.Contain("warning"));
                var json = (Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(report), out _);
                var m = (Dictionary<string, object>)json["markers"];
                Assert.That(m["status"], Is.EqualTo("good"));
                Assert.That((double)m["rmsResidual"], Is.LessThan(MarkerCheck.WarnRms));
                Assert.That((List<object>)json["warnings"], Is.Empty);
            }
        }

        [Test]
        public void CorrespondRefusesOneBasedMarkersAndAcceptsThemWhenAsked()
        {
            var c = SyntheticMarkerCase.Build();
            using (var temp = new TempFolder())
            {
                var (source, _, target) = WriteInputs(temp, c);
                var markers = WriteMarkers(temp, "one-based.json", c.OneBased());
                var map = temp.File("map.json");
                var (code, _, error) = Run("correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers, "--out", map);
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(error, Does.Contain("error: " + markers + ": the markers do not fit the target").And.Contain("look 1-based"));
                Assert.That(File.Exists(map), Is.False);

                var report = temp.File("r.json");
                (code, _, error) = Run("correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers, "--out", map,
                                       "--accept-markers", "--report", report, "--quiet");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                Assert.That(error, Does.StartWith("warning: " + markers + ": markers accepted"));
                var json = (Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(report), out _);
                Assert.That(((Dictionary<string, object>)json["markers"])["status"], Is.EqualTo("accepted"));
                Assert.That(((List<object>)json["warnings"]).Cast<string>().Count(w => w.Contains("markers accepted (--accept-markers)")), Is.EqualTo(1));
            }
        }

        [Test]
        public void AcceptMarkersIsAnOptionOfGenerateAndCorrespond()
        {
            Assert.That(Pipeline.CommandLine.ParseGenerate(new[] { "--accept-markers" }).AcceptMarkers, Is.True);
            Assert.That(Pipeline.CommandLine.ParseGenerate(new string[0]).AcceptMarkers, Is.False);
            using (var temp = new TempFolder())
            {
                File.WriteAllText(temp.File("e.obj"), "v 0 0 0\n");
                var o = new GenerateOptions { SourceNeutral = temp.File("s.obj"), TargetNeutral = temp.File("t.obj"), AcceptMarkers = true };
                o.SourceShapes.Add(temp.File("e.obj"));
                Assert.That(GenerateCommand.Request(o).AcceptMarkers, Is.True, "options → the job's request");
            }
            Assert.That(Pipeline.CommandLine.GenerateUsage, Does.Contain("--accept-markers"));
            Assert.That(Pipeline.CommandLine.CorrespondUsage, Does.Contain("--accept-markers"));
        }

        static int Regex(string text, string what) => System.Text.RegularExpressions.Regex.Matches(text, System.Text.RegularExpressions.Regex.Escape(what)).Count;
    }
}
