using System.IO;
using System.Linq;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>The report's figures (displacements, gradient residuals) are computed only when a
    /// sink reads them; the outputs do not depend on it.</summary>
    public class MeasureWhenAskedTests
    {
        [Test]
        public void WithoutMeasuringTheShapesAreTheSameAndNoStatisticsAreMade()
        {
            var source = Procedural.SourceNeutral();
            var shapes = Procedural.SourceShapes();
            var input = Procedural.SameTopology(source, shapes, source.Positions);
            var measured = DeformationTransfer.Run(input, new TransferOptions());
            var unmeasured = DeformationTransfer.Run(input, new TransferOptions { Measure = false });
            Assert.That(measured.Statistics, Has.Length.EqualTo(shapes.Count));
            Assert.That(measured.Timings.Select(t => t.Key), Does.Contain("measure"));
            Assert.That(unmeasured.Statistics, Is.Null);
            Assert.That(unmeasured.Timings.Select(t => t.Key), Does.Not.Contain("measure"));
            for (int e = 0; e < shapes.Count; e++)
                Assert.That(unmeasured.Shapes[e], Is.EqualTo(measured.Shapes[e]), $"expression {e}");
        }

        [Test]
        public void TheJobMeasuresOnlyForAReport()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("input");
                Pipeline.CommandLine.WriteSample(input);
                GenerateOptions Options(string report)
                {
                    var o = new GenerateOptions
                    {
                        SourceNeutral = Path.Combine(input, "source_neutral.obj"),
                        TargetNeutral = Path.Combine(input, "target_neutral.obj"),
                        OutputFolder = temp.File(report == null ? "plain" : "reported"),
                        ReportPath = report,
                        Quiet = true,
                    };
                    o.SourceShapes.AddRange(Directory.GetFiles(Path.Combine(input, "source_expressions"), "*.obj").OrderBy(f => f));
                    return o;
                }
                var plain = new GenerateJob().Run(GenerateCommand.Request(Options(null)));
                var reported = new GenerateJob().Run(GenerateCommand.Request(Options(temp.File("r.json"))));
                Assert.That(plain.Transfer.Statistics, Is.Null);
                Assert.That(plain.Timings.Select(t => t.Key), Does.Not.Contain("measure"));
                Assert.That(reported.Transfer.Statistics, Has.Length.EqualTo(plain.ShapeNames.Count));
                Assert.That(reported.Timings.Select(t => t.Key), Does.Contain("measure"));
                Assert.That(File.ReadAllText(temp.File("r.json")), Does.Contain("\"gradientResidual\""));
                foreach (var name in plain.ShapeNames)
                    Assert.That(File.ReadAllBytes(Path.Combine(temp.File("plain"), name + ".obj")),
                                Is.EqualTo(File.ReadAllBytes(Path.Combine(temp.File("reported"), name + ".obj"))), name);
            }
        }
    }
}
