using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>Transfer through the triangle map M (equation (10)) between different meshes.</summary>
    public class DifferentTopologyTransferTests
    {
        static readonly ObjMesh Source = Procedural.SourceNeutral();
        static readonly List<Vec3[]> Shapes = Procedural.SourceShapes();

        [Test]
        public void SubdividedTargetWithTheExactMapReproducesSubdividedExpressions()
        {
            var sub = new MidpointSubdivision(Source.VertexCount, Source.Triangles);
            var target = sub.Apply(Source.Positions);
            var input = new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target, TargetTriangles = sub.Triangles,
                Map = sub.Map(Source.TriangleCount), Vertices = sub.Vertices(), Alignment = SimilarityTransform.Identity,
            };
            var result = DeformationTransfer.Run(input);
            for (int e = 0; e < Shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], sub.Apply(Shapes[e]), 1e-6, $"expression {e}");
        }

        /// <summary>Markers at the original vertices of a subdivided (and moved, turned, rescaled) copy.</summary>
        static MarkerSet EveryKthVertexAsMarker(int vertexCount, int k) =>
            new MarkerSet(Enumerable.Range(0, vertexCount).Where(i => i % k == 0).Select(i => new MarkerPair(i, i)));

        [Test]
        public void SubdividedTargetFromMarkersReproducesSubdividedExpressionsClosely()
        {
            var sub = new MidpointSubdivision(Source.VertexCount, Source.Triangles);
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            Func<Vec3, Vec3> f = p => 0.01 * (rx * p) + new Vec3(1, 2, 3);
            var target = Procedural.Map(sub.Apply(Source.Positions), f);
            // About 40 markers spread over the head, plus one on each eye (every piece needs one).
            var markers = EveryKthVertexAsMarker(3010, 75);
            markers.Pairs.Add(new MarkerPair(3010, 3010));
            markers.Pairs.Add(new MarkerPair(3010 + 146, 3010 + 146));
            var c = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, target, sub.Triangles, markers, "markers");
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target, TargetTriangles = sub.Triangles,
            }.Through(c));
            // The subdivided surface is the source's own, so the fit can land exactly on it: the
            // remaining error is the fit's residual and the many-to-many M's averaging (measured:
            // 0.0001% mean, 0.004% max). Bound: 0.1% mean and 1% max of each expression's largest
            // displacement — far above the measurement (room for other platforms' round-off), far
            // below a visible error, and broken at once by a wrong M or a wrong anchor (18% before
            // the anchor used the fit's local deformation).
            ReportAndBound(result, Shapes.Select(s => Procedural.Map(sub.Apply(s), f)).ToList(), target, 0.001, 0.01);
        }

        [Test]
        public void OtherTessellationFromMarkersMatchesTheSameHeadSampledThere()
        {
            // The same head at another resolution (40 × 56 instead of 48 × 64 quads, eyes 8 × 12):
            // the truth is known at every target vertex because the head is parametric.
            var p = Procedural.OtherTessellation;
            var target = SampleHead.Neutral(p, "t");
            var truth = SampleHead.ExpressionNames.Select(e => SampleHead.Expression(p, e, e).Positions).ToList();
            var markers = Procedural.OtherTessellationMarkers();
            var c = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, target.Positions, target.Triangles, markers, "markers");
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c));
            // What no method can beat: the source's own piecewise-linear expression read at each
            // target vertex (its nearest point on the source surface). The narrow Gaussians of the
            // mouth corners are only a few quads wide, so the two grids sample their peaks
            // differently; the transfer is bounded against this baseline, not against zero.
            var tree = new TriangleTree(Source.Positions, Source.Triangles);
            var interpolated = Shapes.Select(shape => target.Positions.Select(v =>
            {
                var hit = tree.Closest(v, Vec3.Zero);
                int a = Source.Triangles[3 * hit.Triangle], b = Source.Triangles[3 * hit.Triangle + 1], cc = Source.Triangles[3 * hit.Triangle + 2];
                return v + hit.U * (shape[a] - Source.Positions[a]) + hit.V * (shape[b] - Source.Positions[b]) + hit.W * (shape[cc] - Source.Positions[cc]);
            }).ToArray()).ToList();
            for (int e = 0; e < truth.Count; e++)
            {
                double largest = truth[e].Zip(target.Positions, (a, b) => (a - b).Length).Max();
                double baseline = interpolated[e].Zip(truth[e], (a, b) => (a - b).Length).Max() / largest;
                double ours = result.Shapes[e].Zip(truth[e], (a, b) => (a - b).Length).Max() / largest;
                double oursMean = result.Shapes[e].Zip(truth[e], (a, b) => (a - b).Length).Average() / largest;
                TestContext.WriteLine($"{SampleHead.ExpressionNames[e],-10} transfer max {100 * ours:F2}% mean {100 * oursMean:F3}%; interpolation baseline max {100 * baseline:F2}%");
                MeshAssert.AllFinite(result.Shapes[e], SampleHead.ExpressionNames[e]);
                Assert.That(ours, Is.LessThan(1.5 * baseline + 0.01), SampleHead.ExpressionNames[e] + ": max deviation against the sampling baseline");
                Assert.That(oursMean, Is.LessThan(0.01), SampleHead.ExpressionNames[e] + ": mean deviation");
            }
        }

        [Test]
        public void OtherProportionsAndTessellationAgreeWithTheSameTopologyTransfer()
        {
            // Target: the sample's target head (other proportions) at another tessellation. No
            // closed-form truth, so compare with the same-topology transfer onto the same head at
            // the source's tessellation, read at each vertex's nearest point on that surface.
            var sameTopologyTarget = SampleHead.Neutral(SampleHead.TargetProportions, "t48");
            var reference = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, sameTopologyTarget.Positions));
            var p = SampleHead.TargetProportions.WithResolution(40, 56, 8, 12);
            var target = SampleHead.Neutral(p, "t40");
            var c = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, target.Positions, target.Triangles,
                                               Procedural.OtherTessellationMarkers(), "markers");
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c));
            // Read within the same piece: the eyeballs poke through the head's surface, and an eye
            // vertex must not read the head's motion.
            var tree = new TriangleTree(sameTopologyTarget.Positions, sameTopologyTarget.Triangles);
            var referencePiece = MeshAdjacency.Pieces(sameTopologyTarget.VertexCount, sameTopologyTarget.Triangles, null, out int pieceCount);
            var referenceTrianglePiece = Enumerable.Range(0, sameTopologyTarget.TriangleCount).Select(t => referencePiece[sameTopologyTarget.Triangles[3 * t]]).ToArray();
            var targetPiece = MeshAdjacency.Pieces(target.VertexCount, target.Triangles, null, out _);
            var hits = target.Positions.Select((v, i) =>
            {
                var allowed = new bool[pieceCount];
                allowed[targetPiece[i]] = true; // both meshes list head, left eye, right eye in that order
                return tree.Closest(v, Vec3.Zero, double.PositiveInfinity, referenceTrianglePiece, allowed);
            }).ToArray();
            var tri = sameTopologyTarget.Triangles;
            for (int e = 0; e < Shapes.Count; e++)
            {
                var r = reference.Shapes[e];
                var expected = target.Positions.Select((v, i) =>
                {
                    var h = hits[i];
                    int a = tri[3 * h.Triangle], b = tri[3 * h.Triangle + 1], cc = tri[3 * h.Triangle + 2];
                    var t = sameTopologyTarget.Positions;
                    return v + h.U * (r[a] - t[a]) + h.V * (r[b] - t[b]) + h.W * (r[cc] - t[cc]);
                }).ToArray();
                double largest = expected.Zip(target.Positions, (a, b) => (a - b).Length).Max();
                var d = result.Shapes[e].Zip(expected, (a, b) => (a - b).Length).ToList();
                double mean = d.Average() / largest;
                TestContext.WriteLine($"{SampleHead.ExpressionNames[e],-10} mean {100 * mean:F3}%  max {100 * d.Max() / largest:F2}% of the largest displacement (target vertex {d.IndexOf(d.Max())} of {target.VertexCount})");
                // Same bound as the mean of the re-tessellation test above: both compare against a
                // piecewise-linear reading of the same motion on another grid.
                Assert.That(mean, Is.LessThan(0.01), SampleHead.ExpressionNames[e]);
            }
        }

        /// <summary>Prints, per expression, the mean and max deviation from the truth relative to
        /// the expression's largest displacement, and bounds them.</summary>
        static void ReportAndBound(TransferResult result, List<Vec3[]> truth, Vec3[] target, double meanBound, double maxBound)
        {
            for (int e = 0; e < truth.Count; e++)
            {
                double largest = truth[e].Zip(target, (a, b) => (a - b).Length).Max();
                var d = result.Shapes[e].Zip(truth[e], (a, b) => (a - b).Length).ToList();
                double mean = d.Average() / largest, max = d.Max() / largest;
                int worst = d.IndexOf(d.Max());
                TestContext.WriteLine($"{SampleHead.ExpressionNames[e],-10} mean {100 * mean:F4}%  max {100 * max:F4}% of the largest displacement (at target vertex {worst})");
                MeshAssert.AllFinite(result.Shapes[e], SampleHead.ExpressionNames[e]);
                Assert.That(mean, Is.LessThan(meanBound), SampleHead.ExpressionNames[e] + " mean");
                Assert.That(max, Is.LessThan(maxBound), SampleHead.ExpressionNames[e] + " max");
            }
        }
    }
}
