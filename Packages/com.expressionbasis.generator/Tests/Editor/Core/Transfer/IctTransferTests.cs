using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>The real head: the ICT Face Model (26,719 vertices, 56 pieces, 57 expressions).
    /// Skipped with a message where ../shared/data is absent.</summary>
    [Category("ICT")]
    public class IctTransferTests
    {
        static string Ict => SharedData.IctOrIgnore();

        static List<string> ExpressionFiles(string ict) =>
            Directory.GetFiles(ict, "*.obj")
                .Where(f => { var n = Path.GetFileNameWithoutExtension(f); return n != "generic_neutral_mesh" && !n.StartsWith("identity", StringComparison.Ordinal); })
                .OrderBy(f => f, StringComparer.Ordinal).ToList();

        [Test]
        public void TheHeadHas57ExpressionsAnd56Pieces()
        {
            var ict = Ict;
            Assert.That(ExpressionFiles(ict).Count, Is.EqualTo(57));
            var neutral = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"));
            var plan = FixedVertices.Plan(neutral.Positions, neutral.Triangles, Enumerable.Repeat(true, neutral.TriangleCount).ToArray(), null);
            Assert.That(plan.ComponentCount, Is.EqualTo(56));
        }

        [Test]
        public void UniformScaleAndTranslationOfTheWholeHeadGiveScaledExpressions()
        {
            var ict = Ict;
            var neutral = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var shapes = ExpressionFiles(ict).Select(f => ObjMesh.Read(f, keepLayout: false).Positions).ToList();
            var t = new Vec3(12, -3, 40);
            Func<Vec3, Vec3> f = p => 1.7 * p + t;
            var result = DeformationTransfer.Run(Procedural.SameTopology(neutral, shapes, Procedural.Map(neutral.Positions, f)));
            Assert.That(result.AnchorCount, Is.GreaterThan(0), "some pieces have no still vertex");
            for (int e = 0; e < shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], Procedural.Map(shapes[e], f), 1e-6, Path.GetFileName(ExpressionFiles(ict)[e]));
        }

        [Test]
        public void AllExpressionsOntoASeededIdentityMatchTheLinearModel()
        {
            var ict = Ict;
            using (var temp = new TempFolder())
            {
                var target = IctTarget.Build(ict);
                var targetPath = temp.File("target.obj");
                File.WriteAllText(targetPath, MeshToString.Write(target, target.Positions));
                var options = new GenerateOptions
                {
                    SourceNeutral = Path.Combine(ict, "generic_neutral_mesh.obj"),
                    TargetNeutral = targetPath,
                    OutputFolder = temp.File("out"),
                    ReportPath = temp.File("report.json"),
                };
                options.SourceShapes.AddRange(ExpressionFiles(ict));
                var job = new GenerateJob().Run(GenerateCommand.Request(options));
                Assert.That(job.ShapeNames.Count, Is.EqualTo(57));

                var neutral = ObjMesh.Read(options.SourceNeutral, keepLayout: false);
                double sum = 0;
                var lines = new List<string>();
                for (int e = 0; e < job.ShapeNames.Count; e++)
                {
                    var written = ObjMesh.Read(Path.Combine(options.OutputFolder, job.ShapeNames[e] + ".obj"));
                    Assert.That(written.VertexCount, Is.EqualTo(target.VertexCount));
                    Assert.That(written.FaceStart, Is.EqualTo(target.FaceStart));
                    Assert.That(written.CornerPosition, Is.EqualTo(target.CornerPosition));
                    Assert.That(written.CornerTexCoord, Is.EqualTo(target.CornerTexCoord));
                    MeshAssert.AllFinite(written.Positions, job.ShapeNames[e]);

                    var expression = ObjMesh.Read(ExpressionFiles(ict)[e], keepLayout: false).Positions;
                    double largest = 0, deviation = 0;
                    for (int v = 0; v < target.VertexCount; v++)
                    {
                        var displacement = expression[v] - neutral.Positions[v];
                        largest = Math.Max(largest, displacement.Length);
                        deviation += (written.Positions[v] - (target.Positions[v] + displacement)).Length;
                    }
                    double relative = deviation / target.VertexCount / largest;
                    sum += relative;
                    lines.Add($"{job.ShapeNames[e],-20} {100 * relative:F2}%");
                    Assert.That(relative, Is.LessThan(0.05), $"{job.ShapeNames[e]}: mean deviation from the linear model");
                }
                double average = sum / job.ShapeNames.Count;
                TestContext.WriteLine(string.Join("\n", lines));
                TestContext.WriteLine($"average mean deviation: {100 * average:F2}% of each shape's largest displacement");
                Assert.That(average, Is.LessThan(0.02));
                var pupil = job.ShapeNames.ToList().IndexOf("PupilDilate_L");
                Assert.That(pupil, Is.GreaterThanOrEqualTo(0));
            }
        }
    }
}
