using System;
using System.IO;
using System.Text.RegularExpressions;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>Issue 7: a tampered map was accepted: a rotation of nine zeros (outputs half a unit
    /// off), empty pairs, a rotation of 1e300 (exit 1 naming no file). The alignment must be a
    /// similarity (orthonormal R with det +1, positive finite scale) and the pairs non-empty.</summary>
    public class TamperedMapTests
    {
        static readonly Regex Rotation = new Regex("\"rotation\": \\[[^\\]]*\\]");

        static string WithRotation(string json, string nine) => Rotation.Replace(json, "\"rotation\": [" + nine + "]", 1);

        /// <summary>Reads <paramref name="json"/> as a map of the one-triangle fixture.</summary>
        static MeshCorrespondence Read(TempFolder temp, string json)
        {
            var path = temp.File("map.json");
            File.WriteAllText(path, json);
            return MapFile.Read(path, MapFixtures.OneTriangle, MapFixtures.OneTriangle);
        }

        static MarkerException Refused(TempFolder temp, string json, params string[] fragments)
        {
            var e = Assert.Throws<MarkerException>(() => Read(temp, json));
            Assert.That(e.Message, Does.StartWith(temp.File("map.json") + ":"));
            Assert.That(e.Line, Is.GreaterThan(0), e.Message);
            foreach (var f in fragments) Assert.That(e.Message, Does.Contain(f));
            return e;
        }

        static string Good => MapFile.ToJson(MapFixtures.OneTriangleMap());

        static int LineOf(string json, string fragment) => json.Substring(0, json.IndexOf(fragment, StringComparison.Ordinal)).Split('\n').Length;

        [Test]
        public void TheFixtureReads()
        {
            using (var temp = new TempFolder())
            {
                var c = Read(temp, Good);
                Assert.That(c.Alignment.Scale, Is.EqualTo(2));
                Assert.That(c.Map.Count, Is.EqualTo(1));
            }
        }

        [Test]
        public void ARotationOfNineZerosIsRefusedOnItsLine()
        {
            using (var temp = new TempFolder())
            {
                var json = WithRotation(Good, "0, 0, 0, 0, 0, 0, 0, 0, 0");
                var e = Refused(temp, json, "\"alignment.rotation\" is not a rotation", "‖RᵀR − I‖ = 1.73205");
                Assert.That(e.Line, Is.EqualTo(LineOf(json, "\"rotation\":")));
            }
        }

        [TestCase("1e300, 0, 0, 0, 1, 0, 0, 0, 1", "not a rotation")]
        [TestCase("1e200, 1e200, 0, 0, 1, 0, 0, 0, 1", "not a rotation")]
        [TestCase("1.001, 0, 0, 0, 1, 0, 0, 0, 1", "not a rotation")]
        [TestCase("1, 0, 0, 0, 1, 0, 0, 0, 0", "not a rotation")]
        [TestCase("2, 0, 0, 0, 0.5, 0, 0, 0, 1", "not a rotation")]        // det 1, not orthonormal
        [TestCase("1, 0, 0, 0, 1, 0, 0, 0, -1", "determinant -1")]         // a reflection
        [TestCase("0, 1, 0, 1, 0, 0, 0, 0, 1", "determinant -1")]
        public void MatricesThatAreNoRotationAreRefused(string nine, string fragment)
        {
            using (var temp = new TempFolder())
                Refused(temp, WithRotation(Good, nine), "\"alignment.rotation\"", fragment);
        }

        [Test]
        public void RotationsAsTheFitWritesThemRead()
        {
            using (var temp = new TempFolder())
            {
                // 30° about (1, 2, 3)/√14, as doubles print; and the same perturbed by 1e-9 (well
                // inside the 1e-6 tolerance: a map from another build or rounded by a tool).
                var axis = new Geometry.Vec3(1, 2, 3).Normalized();
                double a = Math.PI / 6, c = Math.Cos(a), s = Math.Sin(a), t = 1 - c;
                double x = axis.X, y = axis.Y, z = axis.Z;
                var r = new[] { t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c, t * y * z - s * x,
                                t * x * z - s * y, t * y * z + s * x, t * z * z + c };
                var nine = string.Join(", ", Array.ConvertAll(r, v => v.ToString("R", System.Globalization.CultureInfo.InvariantCulture)));
                var m = Read(temp, WithRotation(Good, nine));
                Assert.That(m.Alignment.Rotation.M01, Is.EqualTo(r[1]));
                r[4] += 1e-9;
                nine = string.Join(", ", Array.ConvertAll(r, v => v.ToString("R", System.Globalization.CultureInfo.InvariantCulture)));
                Assert.That(Read(temp, WithRotation(Good, nine)).Alignment.Rotation.M11, Is.EqualTo(r[4]));
            }
        }

        [TestCase("0")]
        [TestCase("-2")]
        [TestCase("1e-320")]   // positive, but its inverse overflows
        public void AScaleThatIsNotPositiveAndFiniteIsRefused(string scale)
        {
            using (var temp = new TempFolder())
                Refused(temp, Good.Replace("\"scale\": 2,", "\"scale\": " + scale + ","), "\"alignment.scale\"", "positive and finite");
        }

        [Test]
        public void ATranslationOrDeformedSourceBeyond1e100IsRefused()
        {
            using (var temp = new TempFolder())
            {
                Refused(temp, Good.Replace("\"translation\": [0.5, 0, 0]", "\"translation\": [0.5, 1e300, 0]"), "\"alignment.translation\" has 1E+300");
                Refused(temp, Good.Replace("\"deformedSource\": [0, 0, 0,", "\"deformedSource\": [0, -1e200, 0,"), "\"deformedSource\"[1] is -1E+200");
            }
        }

        [Test]
        public void EmptyPairsAreRefused()
        {
            using (var temp = new TempFolder())
            {
                var json = Good.Replace("\"source\": [0]", "\"source\": []").Replace("\"target\": [0]", "\"target\": []");
                Assert.That(json, Does.Contain("\"source\": []").And.Contain("\"target\": []"));
                var e = Refused(temp, json, "\"pairs\" is empty");
                Assert.That(e.Line, Is.EqualTo(LineOf(json, "\"pairs\":")));
            }
        }

        [Test]
        public void GenerateWithATamperedMapExitsWith3NamingTheMap()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("input");
                ExpressionBasis.Samples.SampleHeadFiles.Write(input);
                var source = Path.Combine(input, "source_neutral.obj");
                var target = SampleHead.Neutral(Procedural.OtherTessellation, "t");
                var targetPath = temp.File("other_tessellation.obj");
                File.WriteAllText(targetPath, MeshToString.Write(target, target.Positions));
                var markers = temp.File("markers.json");
                File.WriteAllText(markers, Procedural.OtherTessellationMarkers().ToJson());
                var map = temp.File("map.json");
                Assert.That(CommandLine.Run(new[] { "correspond", "--source-neutral", source, "--target-neutral", targetPath, "--markers", markers,
                    "--out", map, "--quiet" }, TextWriter.Null, TextWriter.Null), Is.EqualTo(ExitCode.Success));
                var good = File.ReadAllText(map);
                foreach (var bad in new[] { WithRotation(good, "0, 0, 0, 0, 0, 0, 0, 0, 0"), WithRotation(good, "1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300") })
                {
                    File.WriteAllText(map, bad);
                    var err = new StringWriter();
                    int code = CommandLine.Run(new[] { "generate", "--source-neutral", source, "--source-shapes", Path.Combine(input, "source_expressions"),
                        "--target-neutral", targetPath, "--map", map, "--out", temp.File("out"), "--quiet" }, TextWriter.Null, err);
                    Assert.That(code, Is.EqualTo(ExitCode.BadInput), err.ToString());
                    Assert.That(err.ToString(), Does.Contain(map + ":" + LineOf(bad, "\"rotation\":") + ": \"alignment.rotation\" is not a rotation"));
                }
                Assert.That(Directory.Exists(temp.File("out")) ? Directory.GetFiles(temp.File("out")) : new string[0], Is.Empty, "nothing written");
            }
        }
    }
}
