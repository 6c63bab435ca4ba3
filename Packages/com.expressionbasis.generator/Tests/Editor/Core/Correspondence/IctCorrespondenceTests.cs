using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>The ICT face (vertices 0–9408) onto a re-tessellated, renumbered and moved copy,
    /// with the 68 landmarks as markers. Skipped where ../shared/data is absent.</summary>
    [Category("ICT")]
    public class IctCorrespondenceTests
    {
        [Test]
        public void FaceOntoAnotherTessellationFromThe68Landmarks()
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var names = new[] { "jawOpen", "mouthSmile_L", "eyeBlink_R", "browInnerUp_L", "mouthPucker", "cheekPuff_R" };
            var shapes = names.Select(n => IctFace.ExtractPositions(ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions)).ToList();
            var retessellated = IctFace.Retessellate(face, 7, out var permutation);
            // Into another frame: metres, Z-up, elsewhere.
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            Func<Vec3, Vec3> f = p => 0.01 * (rx * p) + new Vec3(0.3, -0.2, 1.1);
            var target = retessellated.Positions.Select(f).ToArray();
            var markers = IctFace.Landmarks(ict, permutation);
            Assert.That(markers.Pairs.Count, Is.EqualTo(68));

            var c = MeshCorrespondence.Compute(face.Positions, face.Triangles, target, retessellated.Triangles, markers, "landmarks");
            foreach (var round in c.Rounds)
                TestContext.WriteLine($"w_C {round.ClosestPointWeight,6}: energy {round.Energy:G4}, distance mean {round.MeanDistance:E2} max {round.MaxDistance:E2} × diagonal");
            Assert.That(c.Rounds.Last().MeanDistance, Is.LessThan(c.Rounds.First().MeanDistance), "the closest-point rounds bring the fit onto the target");
            Assert.That(c.Rounds.Last().MeanDistance, Is.LessThan(1e-3));
            Assert.That(c.Alignment.Scale, Is.EqualTo(0.01).Within(1e-4));

            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = face.Positions, SourceTriangles = face.Triangles, SourceShapes = shapes,
                TargetNeutral = target, TargetTriangles = retessellated.Triangles,
            }.Through(c));
            double sumMean = 0;
            for (int e = 0; e < shapes.Count; e++)
            {
                var truth = IctFace.Permute(shapes[e], permutation).Select(f).ToArray();
                double largest = truth.Zip(target, (a, b) => (a - b).Length).Max();
                var d = result.Shapes[e].Zip(truth, (a, b) => (a - b).Length).ToList();
                double mean = d.Average() / largest, max = d.Max() / largest;
                sumMean += mean;
                TestContext.WriteLine($"{names[e],-14} mean {100 * mean:F3}%  max {100 * max:F2}% of the largest displacement");
                MeshAssert.AllFinite(result.Shapes[e], names[e]);
                // Bounds: the same surface re-triangulated, so the fit is near exact; what remains
                // is the averaging of many-to-many M across the changed diagonals (a quad's two
                // triangles get the gradients of the source's two) and the fit's residual.
                Assert.That(mean, Is.LessThan(0.01), names[e] + " mean");
                Assert.That(max, Is.LessThan(0.10), names[e] + " max");
            }
            TestContext.WriteLine($"average mean deviation {100 * sumMean / shapes.Count:F3}%");
        }
    }
}
