using System;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Issue 7: coordinates the solve cannot carry (`v 1e200 0 0` ended in "algorithm failed
    /// to converge", `1e150` in outputs near 1e148 and exit 0) are refused when the file is read,
    /// naming the file and the vertex's line; meshes in any sane unit or place still read.</summary>
    public class CoordinateRangeTests
    {
        /// <summary>An n × n grid of quads with edge <paramref name="edge"/> at <paramref name="offset"/>,
        /// one `v` per line from line 2 (line 1 is a comment); <paramref name="extra"/> is appended.</summary>
        static string Grid(int n, double edge, double offset = 0, string extra = "")
        {
            var sb = new StringBuilder("# grid\n");
            for (int y = 0; y < n; y++)
                for (int x = 0; x < n; x++)
                    sb.Append(FormattableString.Invariant($"v {offset + x * edge:R} {offset + y * edge:R} {offset:R}\n"));
            sb.Append(extra);
            for (int y = 0; y + 1 < n; y++)
                for (int x = 0; x + 1 < n; x++)
                {
                    int a = y * n + x + 1;
                    sb.Append(FormattableString.Invariant($"f {a} {a + 1} {a + n + 1} {a + n}\n"));
                }
            return sb.ToString();
        }

        /// <summary>The grid with vertex <paramref name="index"/> (0-based) moved to (x, 0, 0).</summary>
        static string WithVertex(string obj, int index, string x)
        {
            var lines = obj.Split('\n');
            lines[index + 1] = "v " + x + " 0 0";
            return string.Join("\n", lines);
        }

        static ObjMesh ReadText(TempFolder temp, string text, string name = "t.obj")
        {
            var path = temp.File(name);
            File.WriteAllText(path, text);
            return ObjMesh.Read(path);
        }

        static ObjFormatException Refused(TempFolder temp, string text, int line, params string[] fragments)
        {
            var path = temp.File("t.obj");
            File.WriteAllText(path, text);
            var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Read(path));
            ObjTestSupport.AssertNames(e, path, line);
            foreach (var f in fragments) Assert.That(e.Problem, Does.Contain(f));
            return e;
        }

        [Test]
        public void AVertexAt1e200IsRefusedWithItsLine()
        {
            using (var temp = new TempFolder())
            {
                // Vertex 12 (0-based) is on line 14.
                Refused(temp, WithVertex(Grid(8, 0.3), 12, "1e200"), 14, "1E+200", "1e100");
            }
        }

        [Test]
        public void AVertexAt1e150IsRefused()
        {
            using (var temp = new TempFolder())
                Refused(temp, WithVertex(Grid(8, 0.3), 20, "1e150"), 22, "1E+150", "1e100");
        }

        [Test]
        public void AFarVertexIsRefusedAgainstTheMedianEdge()
        {
            using (var temp = new TempFolder())
            {
                var e = Refused(temp, WithVertex(Grid(8, 0.3), 20, "1e50"), 22, "1E+50", "median edge length (0.3)", "3.33E+50 times");
                Assert.That(e.Problem, Does.Contain("misplaced, or the unit wrong"));
                // Negative coordinates and the y and z slots count alike.
                var lines = Grid(8, 0.3).Split('\n');
                lines[5] = "v 0 0 -1e16";
                Refused(temp, string.Join("\n", lines), 6, "-1E+16");
            }
        }

        [Test]
        public void AVertexAtTheEdgeLimitReadsAndOneJustBeyondIsRefused()
        {
            // The check first counts edges against a bound with a margin and takes the exact median
            // only where that cannot decide: at the limit (1e15 × 0.25 exactly) it must still be exact.
            using (var temp = new TempFolder())
            {
                Assert.That(ReadText(temp, WithVertex(Grid(8, 0.25), 20, "2.5e14")).Positions[20].X, Is.EqualTo(2.5e14));
                Assert.That(ReadText(temp, WithVertex(Grid(8, 0.25), 20, "1e14")).Positions[20].X, Is.EqualTo(1e14));
                Refused(temp, WithVertex(Grid(8, 0.25), 20, "2.5000000000001e14"), 22, "median edge length (0.25)");
                Refused(temp, WithVertex(Grid(8, 0.25), 20, "-2.5000000000001e14"), 22, "median edge length (0.25)");
            }
        }

        [Test]
        public void AWholeMeshScaledBy1e200IsRefused()
        {
            using (var temp = new TempFolder())
            {
                // Consistent with its own edges, but squares of 1e200 overflow: the absolute limit.
                Refused(temp, Grid(6, 1e200), 3, "1e100");
            }
        }

        [Test]
        public void MeshesInAnySaneUnitOrPlaceRead()
        {
            using (var temp = new TempFolder())
            {
                foreach (double edge in new[] { 1e-6, 0.003, 1, 1000, 3e7, 1e-200, 1e60 })
                    Assert.That(ReadText(temp, Grid(6, edge)).VertexCount, Is.EqualTo(36), $"edge {edge:R}");
                // Kilometre edges far from the origin (map coordinates) and a millimetre mesh a
                // kilometre away: well inside 1e15 edges.
                Assert.That(ReadText(temp, Grid(6, 1000, 6.4e6)).VertexCount, Is.EqualTo(36));
                Assert.That(ReadText(temp, Grid(6, 1e-3, 1e3)).VertexCount, Is.EqualTo(36));
            }
        }

        [Test]
        public void AStrayVertexWithin1e15EdgesReads()
        {
            using (var temp = new TempFolder())
            {
                // Unused and used strays at 1e14 edges, and the limit itself, pass.
                Assert.That(ReadText(temp, Grid(6, 0.5, 0, "v 5e13 0 0\n")).VertexCount, Is.EqualTo(37));
                Assert.That(ReadText(temp, WithVertex(Grid(6, 0.5), 7, "-5e13")).VertexCount, Is.EqualTo(36));
                Assert.That(ReadText(temp, Grid(6, 0.5, 0, "v 5e14 0 0\n")).VertexCount, Is.EqualTo(37));
                // An unused stray beyond it is refused like a used one (it would be written back).
                Refused(temp, Grid(6, 0.5, 0, "v 6e14 0 0\n"), 38, "6E+14 is 1.2E+15 times");
            }
        }

        [Test]
        public void CollapsedFacesDoNotShrinkTheScale()
        {
            using (var temp = new TempFolder())
            {
                // Most faces collapsed onto vertex 1: zero-length edges are left out of the median.
                var text = Grid(4, 2) + string.Concat(Enumerable.Repeat("f 1 1 1\n", 200)) + "v 1e12 0 0\n";
                Assert.That(ReadText(temp, text).VertexCount, Is.EqualTo(17));
                Assert.That(CoordinateRange.MedianEdgeLength(ObjMesh.Parse(text, "c.obj")), Is.EqualTo(2));
                // Every edge of length 0: no scale to measure against, only the absolute limit.
                Assert.That(ReadText(temp, "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\nv 1e40 0 0\n").VertexCount, Is.EqualTo(4));
            }
        }

        [Test]
        public void TheMedianEdgeIsTheMedian()
        {
            // A triangle with sides 3, 4, 5 and a far one with sides 100, 100, 100·√2.
            var m = ObjMesh.Parse("v 0 0 0\nv 3 0 0\nv 3 4 0\nv 0 0 50\nv 100 0 50\nv 100 100 50\nf 1 2 3\nf 4 5 6\n", "m.obj");
            Assert.That(CoordinateRange.MedianEdgeLength(m), Is.EqualTo(100));
        }

        [Test]
        public void ParsedTextKeepsAcceptingAnyFiniteDouble()
        {
            // The writer's round-trip guarantee is for every double; only files are range-checked.
            Assert.That(ObjMesh.Parse(WithVertex(Grid(4, 1), 3, "1e300"), "p.obj").Positions[3].X, Is.EqualTo(1e300));
        }

        [Test]
        public void GenerateWithAFarVertexExitsWith3NamingTheTarget()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("input");
                ExpressionBasis.Samples.SampleHeadFiles.Write(input);
                var target = Path.Combine(input, "target_neutral.obj");
                var lines = File.ReadAllLines(target);
                int v = Array.FindIndex(lines, l => l.StartsWith("v ", StringComparison.Ordinal)) + 5;
                lines[v] = "v 1e200 0 0";
                File.WriteAllLines(target, lines);
                var err = new StringWriter();
                int code = CommandLine.Run(new[] { "generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", target, "--out", temp.File("out"), "--quiet" },
                    TextWriter.Null, err);
                Assert.That(code, Is.EqualTo(ExitCode.BadInput), err.ToString());
                Assert.That(err.ToString(), Does.Contain(target + ":" + (v + 1).ToString(CultureInfo.InvariantCulture) + ": vertex coordinate 1E+200"));
            }
        }
    }
}
