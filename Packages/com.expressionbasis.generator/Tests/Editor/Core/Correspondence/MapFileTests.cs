using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>`correspond` saves M; `generate --map` reuses it; `generate --markers` computes it.</summary>
    public class MapFileTests
    {
        /// <summary>Writes the sample source (six expressions) and the same head at another
        /// resolution as target, with markers where both grids have vertices.</summary>
        static (string source, string shapes, string target, string markers) Inputs(TempFolder temp)
        {
            var input = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(input);
            var target = SampleHead.Neutral(Procedural.OtherTessellation, "t");
            var targetPath = temp.File("other_tessellation.obj");
            File.WriteAllText(targetPath, MeshToString.Write(target, target.Positions));
            var markers = Procedural.OtherTessellationMarkers();
            var markerPath = temp.File("markers.json");
            File.WriteAllText(markerPath, markers.ToJson());
            return (Path.Combine(input, "source_neutral.obj"), Path.Combine(input, "source_expressions"), targetPath, markerPath);
        }

        static int Run(params string[] args) => Pipeline.CommandLine.Run(args, TextWriter.Null, TextWriter.Null);

        [Test]
        public void SavedMapGivesTheSameOutputsAsMarkers()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                var err = new StringWriter();
                Assert.That(Pipeline.CommandLine.Run(new[] { "correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers,
                    "--out", temp.File("map.json"), "--report", temp.File("c.json") }, TextWriter.Null, err), Is.EqualTo(0), err.ToString());
                Assert.That(err.ToString(), Does.Contain("round w_C=").And.Contain("distance to target"), "each round goes to the progress output");
                var report = File.ReadAllText(temp.File("c.json"));
                Assert.That(report, Does.Contain("\"meanDistance\"").And.Contain("\"energy\""));

                Assert.That(Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                    "--markers", markers, "--out", temp.File("a"), "--quiet"), Is.EqualTo(0));
                Assert.That(Run("generate", "--source-neutral", source, "--source-shapes", shapes, "--target-neutral", target,
                    "--map", temp.File("map.json"), "--out", temp.File("b"), "--quiet"), Is.EqualTo(0));
                foreach (var name in SampleHead.ExpressionNames)
                {
                    var a = ObjMesh.Read(temp.File("a/" + name + ".obj")).Positions;
                    var b = ObjMesh.Read(temp.File("b/" + name + ".obj")).Positions;
                    Assert.That(MeshAssert.MaxDistance(a, b), Is.LessThan(1e-9), name);
                }
            }
        }

        [Test]
        public void AMapForOtherMeshesIsRefused()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                Assert.That(Run("correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers, "--out", temp.File("map.json"), "--quiet"), Is.EqualTo(0));
                var err = new StringWriter();
                // Source and target swapped: the fingerprints do not match.
                File.Copy(target, temp.File("shape.obj"));
                int code = Pipeline.CommandLine.Run(new[] { "generate", "--source-neutral", target, "--source-shapes", temp.File("shape.obj"),
                    "--target-neutral", source, "--map", temp.File("map.json"), "--out", temp.File("x") }, TextWriter.Null, err);
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(err.ToString(), Does.Contain("map.json").And.Contain("was made for a source of"));
            }
        }

        [Test]
        public void AMalformedMapNamesTheFieldAndItsLine()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, markers) = Inputs(temp);
                var map = temp.File("map.json");
                Assert.That(Run("correspond", "--source-neutral", source, "--target-neutral", target, "--markers", markers, "--out", map, "--quiet"), Is.EqualTo(0));
                var text = File.ReadAllText(map);
                foreach (var (broken, fragment) in new[]
                {
                    (text.Replace("\"scale\":", "\"scale\": \"big\", \"was\":"), "\"scale\" must be a number"),
                    (text.Replace("\"weight\": [", "\"weight\": [7, "), "\"weight\""),
                    (text.Replace("\"deformedSource\"", "\"deformedSourceX\""), "\"deformedSource\" is missing"),
                })
                {
                    File.WriteAllText(map, broken);
                    var err = new StringWriter();
                    int code = Pipeline.CommandLine.Run(new[] { "generate", "--source-neutral", source, "--source-shapes", shapes,
                        "--target-neutral", target, "--map", map, "--out", temp.File("x") }, TextWriter.Null, err);
                    Assert.That(code, Is.EqualTo(ExitCode.BadInput), err.ToString());
                    Assert.That(err.ToString(), Does.Contain("map.json:").And.Contain(fragment));
                }
            }
        }

        [Test]
        public void BadMarkersExitWith3()
        {
            using (var temp = new TempFolder())
            {
                var (source, shapes, target, _) = Inputs(temp);
                var bad = temp.File("bad.json");
                File.WriteAllText(bad, new MarkerSet(new[] { new MarkerPair(1, 1), new MarkerPair(2, 99999), new MarkerPair(3, 3) }).ToJson());
                var err = new StringWriter();
                int code = Pipeline.CommandLine.Run(new[] { "generate", "--source-neutral", source, "--source-shapes", shapes,
                    "--target-neutral", target, "--markers", bad, "--out", temp.File("x") }, TextWriter.Null, err);
                Assert.That(code, Is.EqualTo(ExitCode.BadInput));
                Assert.That(err.ToString(), Does.Contain("bad.json").And.Contain("pair 2").And.Contain("99999"));
            }
        }
    }
}
