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
    /// <summary>
    /// The whole ICT head (56 pieces) as the template and as the target, from the 68 landmarks
    /// (all on the face): what no marker touches is left out or held, and nothing beyond the
    /// template's reach moves. Skipped where ../shared/data is absent.
    /// </summary>
    [Category("ICT")]
    public class IctPieceTests
    {
        static readonly string[] Names = { "jawOpen", "mouthSmile_L", "eyeBlink_R", "browInnerUp_L", "mouthPucker", "cheekPuff_R" };

        /// <summary>Another frame: metres, Z-up, elsewhere (as <see cref="IctCorrespondenceTests"/>).</summary>
        static Vec3 Frame(Vec3 p) => 0.01 * (new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0) * p) + new Vec3(0.3, -0.2, 1.1);

        static TransferResult Run(Vec3[] source, int[] sourceTriangles, List<Vec3[]> shapes, Vec3[] target, int[] targetTriangles,
                                  MarkerSet markers, out MeshCorrespondence c, TransferOptions options = null)
        {
            c = MeshCorrespondence.Compute(source, sourceTriangles, target, targetTriangles, markers, "landmarks");
            return DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source, SourceTriangles = sourceTriangles, SourceShapes = shapes,
                TargetNeutral = target, TargetTriangles = targetTriangles,
            }.Through(c), options);
        }

        [Test]
        public void WholeHeadOntoTheRetessellatedFaceFromThe68LandmarksIsAsAccurateAsTheFaceAlone()
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var fullShapes = Names.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var face = IctFace.Extract(full, "face");
            var faceShapes = fullShapes.Select(IctFace.ExtractPositions).ToList();
            var retessellated = IctFace.Retessellate(face, 7, out var permutation);
            var target = retessellated.Positions.Select(Frame).ToArray();
            var markers = IctFace.Landmarks(ict, permutation); // face vertices: the same indices in both templates
            MeshAdjacency.Pieces(full.VertexCount, full.Triangles, null, out int pieces);
            Assert.That(pieces, Is.EqualTo(56));

            var whole = Run(full.Positions, full.Triangles, fullShapes, target, retessellated.Triangles, markers, out var wc);
            var faceOnly = Run(face.Positions, face.Triangles, faceShapes, target, retessellated.Triangles, markers, out _);
            // Left out: every source piece but the skin (face, scalp, neck and sockets: vertices 0–14061).
            var used = new bool[full.VertexCount];
            foreach (int s in wc.Map.Source) for (int k = 0; k < 3; k++) used[full.Triangles[3 * s + k]] = true;
            Assert.That(Enumerable.Range(14062, full.VertexCount - 14062).Any(v => used[v]), Is.False, "teeth, eyes, lashes and the rest are left out of M");
            Assert.That(whole.UnmatchedPieceCount, Is.EqualTo(0));

            double sumWhole = 0, sumFace = 0;
            for (int e = 0; e < Names.Length; e++)
            {
                var truth = IctFace.Permute(faceShapes[e], permutation).Select(Frame).ToArray();
                double largest = truth.Zip(target, (a, b) => (a - b).Length).Max();
                double Mean(Vec3[] shape) => shape.Zip(truth, (a, b) => (a - b).Length).Average() / largest;
                double Max(Vec3[] shape) => shape.Zip(truth, (a, b) => (a - b).Length).Max() / largest;
                double mw = Mean(whole.Shapes[e]), mf = Mean(faceOnly.Shapes[e]);
                sumWhole += mw;
                sumFace += mf;
                TestContext.WriteLine($"{Names[e],-14} whole head: mean {100 * mw:F3}% max {100 * Max(whole.Shapes[e]):F2}%; face alone: mean {100 * mf:F3}% max {100 * Max(faceOnly.Shapes[e]):F2}% of the largest displacement");
                MeshAssert.AllFinite(whole.Shapes[e], Names[e]);
                Assert.That(mw, Is.LessThan(0.01), Names[e] + " mean");
                Assert.That(Max(whole.Shapes[e]), Is.LessThan(0.10), Names[e] + " max");
                Assert.That(mw, Is.LessThan(1.1 * mf + 1e-4), Names[e] + ": as accurate as the face alone");
            }
            TestContext.WriteLine($"average mean deviation: whole head {100 * sumWhole / Names.Length:F3}%, face alone {100 * sumFace / Names.Length:F3}%");
        }

        [Test]
        public void FaceTemplateOntoTheWholeHeadLeavesTheBackOfTheHeadAndTheNeckStill()
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var fullShapes = Names.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var faceShapes = fullShapes.Select(IctFace.ExtractPositions).ToList();
            var retessellated = IctFace.Retessellate(full, 11, out var permutation);
            var target = retessellated.Positions.Select(Frame).ToArray();
            var markers = IctFace.Landmarks(ict, null);
            markers = new MarkerSet(markers.Pairs.Select(m => new MarkerPair(m.Source, permutation[m.Target], m.Name)));

            var result = Run(face.Positions, face.Triangles, faceShapes, target, retessellated.Triangles, markers, out var c);
            double diagonal = Bounds.Diagonal(target);
            // Back of the head and the neck: the ICT's "head and neck" vertices (9409–11247) farther
            // than 5% of the diagonal (2.4 cm) from the face: past the border rings (measured:
            // within 3% they still move, by up to 2e-4 × diagonal in jawOpen; from 5% on, not at all).
            var faceTree = new TriangleTree(face.Positions.Select(Frame).ToArray(), face.Triangles);
            var far = Enumerable.Range(9409, 11248 - 9409).Select(v => permutation[v])
                                .Where(v => faceTree.Closest(target[v], Vec3.Zero).Distance > 0.05 * diagonal).ToList();
            TestContext.WriteLine($"{far.Count} of the 1,839 head-and-neck vertices lie farther than 5% of the diagonal from the face; " +
                                  $"{result.UncoveredCount} vertices held beyond the template's reach, {result.UnmatchedCount} in {result.UnmatchedPieceCount} pieces without a counterpart");
            Assert.That(far.Count, Is.GreaterThan(1000));
            Assert.That(result.UnmatchedPieceCount, Is.EqualTo(55), "every piece but the skin has no marker");
            for (int e = 0; e < Names.Length; e++)
            {
                var shape = result.Shapes[e];
                MeshAssert.AllFinite(shape, Names[e]);
                double motion = far.Max(v => (shape[v] - target[v]).Length);
                double skin = Enumerable.Range(0, 9409).Max(v => (shape[permutation[v]] - target[permutation[v]]).Length);
                TestContext.WriteLine(FormattableString.Invariant($"{Names[e],-14} back of head and neck move at most {motion / diagonal:E2} × diagonal (the face {skin / diagonal:E2})"));
                Assert.That(motion, Is.LessThan(1e-4 * diagonal), Names[e]);
                // The face itself, against the ICT's own expression of the whole head.
                var truth = IctFace.Permute(fullShapes[e], permutation).Select(Frame).ToArray();
                var faceVertices = Enumerable.Range(0, 9409).Select(v => permutation[v]).ToList();
                double largest = faceVertices.Max(v => (truth[v] - target[v]).Length);
                double mean = faceVertices.Average(v => (shape[v] - truth[v]).Length) / largest;
                double max = faceVertices.Max(v => (shape[v] - truth[v]).Length) / largest;
                TestContext.WriteLine($"{"",-14} the face deviates: mean {100 * mean:F3}% max {100 * max:F2}% of the largest displacement");
                Assert.That(mean, Is.LessThan(0.01), Names[e] + ": the face, mean (its mouth socket and neck do not hold it back)");
                Assert.That(max, Is.LessThan(0.10), Names[e] + ": the face, max");
                for (int v = 14062; v < full.VertexCount; v++)
                    Assert.That(shape[permutation[v]], Is.EqualTo(target[permutation[v]]), $"{Names[e]}: vertex {v} of a piece without a counterpart stays");
            }
        }
    }
}
