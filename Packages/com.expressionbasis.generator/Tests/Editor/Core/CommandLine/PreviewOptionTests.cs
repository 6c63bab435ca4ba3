using System.IO;
using System.Linq;
using ExpressionBasis.Output;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`generate --preview P.png [--preview-views front,three-quarter]`.</summary>
    public class PreviewOptionTests
    {
        static (int code, string output, string error) Run(params string[] args)
        {
            var output = new StringWriter();
            var error = new StringWriter();
            int code = Pipeline.CommandLine.Run(args, output, error);
            return (code, output.ToString(), error.ToString());
        }

        static readonly string[] Inputs = { "--source-neutral", "s.obj", "--source-shapes", "shapes", "--target-neutral", "t.obj", "--out", "out" };

        [Test]
        public void PreviewViewsAreParsedInTheOrderGiven()
        {
            Assert.That(Pipeline.CommandLine.ParseGenerate(Inputs.Concat(new[] { "--preview", "p.png" }).ToArray()).PreviewViews, Is.Empty, "default: the front view");
            var both = Pipeline.CommandLine.ParseGenerate(Inputs.Concat(new[] { "--preview", "p.png", "--preview-views", "front,three-quarter" }).ToArray());
            Assert.That(both.PreviewViews, Is.EqualTo(new[] { ContactSheetView.Front, ContactSheetView.ThreeQuarter }));
            var one = Pipeline.CommandLine.ParseGenerate(Inputs.Concat(new[] { "--preview-views", "three-quarter", "--preview", "p.png" }).ToArray());
            Assert.That(one.PreviewViews, Is.EqualTo(new[] { ContactSheetView.ThreeQuarter }));
        }

        [Test]
        public void AnUnknownViewIsAUsageErrorNamingIt()
        {
            var (code, _, error) = Run(new[] { "generate" }.Concat(Inputs).Concat(new[] { "--preview", "p.png", "--preview-views", "front,side" }).ToArray());
            Assert.That(code, Is.EqualTo(ExitCode.Usage));
            Assert.That(error, Does.Contain("'side'").And.Contain("three-quarter"));
            Assert.That(Run(new[] { "generate" }.Concat(Inputs).Concat(new[] { "--preview", "p.png", "--preview-views", "front," }).ToArray()).code,
                        Is.EqualTo(ExitCode.Usage), "an empty view name");
            Assert.That(Run(new[] { "generate" }.Concat(Inputs).Concat(new[] { "--preview", "p.png", "--preview-views" }).ToArray()).code,
                        Is.EqualTo(ExitCode.Usage), "no list at all");
        }

        [Test]
        public void PreviewViewsWithoutPreviewIsAUsageError()
        {
            var (code, _, error) = Run(new[] { "generate" }.Concat(Inputs).Concat(new[] { "--preview-views", "front" }).ToArray());
            Assert.That(code, Is.EqualTo(ExitCode.Usage));
            Assert.That(error, Does.Contain("--preview-views").And.Contain("--preview P.png"));
            // Options made in code (batch mode, the bench) are held to it too.
            var options = new GenerateOptions { SourceNeutral = "s.obj", TargetNeutral = "t.obj" };
            options.SourceShapes.Add("shapes");
            options.PreviewViews.Add(ContactSheetView.ThreeQuarter);
            Assert.That(() => GenerateCommand.Request(options), Throws.TypeOf<UsageException>().With.Message.Contain("--preview-views"));
        }

        [Test]
        public void HelpDescribesPreviewViews()
        {
            var (_, output, _) = Run("generate", "--help");
            Assert.That(output, Does.Contain("--preview-views").And.Contain("three-quarter"));
        }

        [Test]
        public void TheSamplesSheetWithBothViewsHasACellPerExpressionAndBothViews()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("input");
                ExpressionBasis.Samples.SampleHeadFiles.Write(input);
                var sheet = temp.File("sheet.png");
                var (code, _, error) = Run("generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", Path.Combine(input, "target_neutral.obj"),
                    "--out", temp.File("out"), "--preview", sheet, "--preview-views", "front,three-quarter", "--quiet");
                Assert.That(code, Is.EqualTo(ExitCode.Success), error);
                var png = File.ReadAllBytes(sheet);
                int width = (png[16] << 24) | (png[17] << 16) | (png[18] << 8) | png[19];
                int height = (png[20] << 24) | (png[21] << 16) | (png[22] << 8) | png[23];
                var layout = ContactSheet.Plan(1 + Samples.SampleHead.ExpressionNames.Length, new[] { "template", "target" }, 2);
                Assert.That((layout.Columns, layout.GridRows), Is.EqualTo((7, 1)));
                Assert.That((width, height), Is.EqualTo((layout.Width, layout.Height)));
            }
        }
    }
}
