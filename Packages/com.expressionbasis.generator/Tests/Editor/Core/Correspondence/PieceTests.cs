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
    /// <summary>
    /// Pieces (connected components) that have no counterpart: source pieces without a marker are
    /// left out of the transfer, target pieces without one stay at the neutral or follow the
    /// surface nearest to them rigidly.
    /// </summary>
    public class PieceTests
    {
        static readonly ObjMesh Source = Procedural.SourceNeutral();
        static readonly List<Vec3[]> Shapes = Procedural.SourceShapes();
        static readonly ObjMesh Other = SampleHead.Neutral(Procedural.OtherTessellation, "other");
        static readonly List<Vec3[]> OtherTruth = SampleHead.ExpressionNames.Select(e => SampleHead.Expression(Procedural.OtherTessellation, e, e).Positions).ToList();

        /// <summary>The markers of <see cref="Procedural.OtherTessellationMarkers"/> on the head only (the first 56).</summary>
        static MarkerSet HeadOnly() => new MarkerSet(Procedural.OtherTessellationMarkers().Pairs.Take(56));

        static TransferResult Transfer(ObjMesh target, MarkerSet markers, TransferOptions options = null, CorrespondenceOptions correspondence = null)
        {
            var c = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, target.Positions, target.Triangles, markers, "markers", correspondence);
            return DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c), options);
        }

        static double Diagonal(ObjMesh m) => Bounds.Diagonal(m.Positions);

        [Test]
        public void SourcePiecesWithoutAMarkerAreLeftOutAndTheTargetsStay()
        {
            // Markers on the head only: the source's eyes are left out (they were refused), and the
            // target's eyes, which no marker touches, have no counterpart and stay at the neutral.
            var result = Transfer(Other, HeadOnly());
            int headVertices = 2 + 39 * 56;
            double diagonal = Diagonal(Other);
            for (int e = 0; e < Shapes.Count; e++)
            {
                string name = SampleHead.ExpressionNames[e];
                var shape = result.Shapes[e];
                MeshAssert.AllFinite(shape, name);
                for (int v = headVertices; v < Other.VertexCount; v++)
                    Assert.That(shape[v], Is.EqualTo(Other.Positions[v]), $"{name}: eye vertex {v} stays at the neutral");
                double largest = OtherTruth[e].Take(headVertices).Zip(Other.Positions, (a, b) => (a - b).Length).Max();
                double mean = shape.Take(headVertices).Zip(OtherTruth[e], (a, b) => (a - b).Length).Average() / largest;
                TestContext.WriteLine($"{name,-10} head mean deviation {100 * mean:F3}% of the largest displacement");
                Assert.That(mean, Is.LessThan(0.01), name + ": the head transfers as well as with the eyes marked");
            }
            Assert.That(result.UnmatchedPieceCount, Is.EqualTo(2));
            Assert.That(result.UnmatchedCount, Is.EqualTo(Other.VertexCount - headVertices));
            Assert.That(diagonal, Is.GreaterThan(0));
        }

        [Test]
        public void RequireAllPiecesRefusesAPieceWithoutAMarkerAsBefore()
        {
            var e = Assert.Throws<MarkerException>(() => Transfer(Other, HeadOnly(), correspondence: new CorrespondenceOptions { RequireAllPieces = true }));
            Assert.That(e.Message, Does.StartWith("markers: 56 markers for a source of 3 connected pieces: 2 piece(s) have none (for example the pieces of source vertices 3010, 3156)")
                                       .And.EndWith("every piece needs at least one marker, or transfer only the pieces that have one"));
        }

        /// <summary>The other-tessellation head with a box "tooth" behind the lower lip: a target
        /// piece that no marker touches.</summary>
        static ObjMesh WithTooth() => SubMesh.WithBox(Other, new Vec3(0, -4.9, 6.5), new Vec3(0.5, 0.2, 0.2), "with tooth");

        [Test]
        public void AnExtraTargetPieceStaysAtTheNeutralAndChangesNothingElse()
        {
            var target = WithTooth();
            var markers = Procedural.OtherTessellationMarkers();
            var with = Transfer(target, markers);
            var without = Transfer(Other, markers);
            double diagonal = Diagonal(Other);
            for (int e = 0; e < Shapes.Count; e++)
            {
                string name = SampleHead.ExpressionNames[e];
                for (int v = Other.VertexCount; v < target.VertexCount; v++)
                    Assert.That(with.Shapes[e][v], Is.EqualTo(target.Positions[v]), $"{name}: tooth vertex {v} stays at the neutral");
                double change = Enumerable.Range(0, Other.VertexCount).Max(v => (with.Shapes[e][v] - without.Shapes[e][v]).Length);
                // Not bit for bit: the fit's closest-point weights are scaled by the target's mean
                // edge length, which counts the tooth's edges (measured: 7e-9 × diagonal).
                Assert.That(change, Is.LessThan(1e-6 * diagonal), name + ": the tooth changes nothing on the head");
            }
            Assert.That(with.UnmatchedPieceCount, Is.EqualTo(1));
            Assert.That(with.UnmatchedCount, Is.EqualTo(8));
        }

        [Test]
        public void WithFollowAnExtraTargetPieceMovesRigidlyWithTheSurfaceNearestToIt()
        {
            var target = WithTooth();
            var result = Transfer(target, Procedural.OtherTessellationMarkers(), new TransferOptions { UnmatchedPieces = UnmatchedPieceMotion.Follow });
            Assert.That(result.FollowingPieceCount, Is.EqualTo(1));
            int first = Other.VertexCount;
            var rest = target.Positions.Skip(first).ToArray();
            var centre = rest.Aggregate(Vec3.Zero, (a, b) => a + b) / rest.Length;
            // The head's vertices within 2 units of the tooth: what it should move with.
            var near = Enumerable.Range(0, first).Where(v => (target.Positions[v] - centre).Length < 2).ToList();
            Assert.That(near.Count, Is.GreaterThan(5));
            double moved = 0;
            for (int e = 0; e < Shapes.Count; e++)
            {
                string name = SampleHead.ExpressionNames[e];
                var tooth = result.Shapes[e].Skip(first).ToArray();
                for (int i = 0; i < 8; i++)
                    for (int j = i + 1; j < 8; j++)
                        Assert.That((tooth[i] - tooth[j]).Length, Is.EqualTo((rest[i] - rest[j]).Length).Within(1e-9 * Diagonal(Other)), $"{name}: rigid");
                var toothMotion = tooth.Zip(rest, (a, b) => a - b).Aggregate(Vec3.Zero, (a, b) => a + b) / 8;
                var surfaceMotion = near.Aggregate(Vec3.Zero, (a, v) => a + (result.Shapes[e][v] - target.Positions[v])) / near.Count;
                TestContext.WriteLine(FormattableString.Invariant($"{name,-10} tooth moves {toothMotion.Length:F4}, the surface within 2 units {surfaceMotion.Length:F4} (difference {(toothMotion - surfaceMotion).Length:F4})"));
                Assert.That((toothMotion - surfaceMotion).Length, Is.LessThan(0.5 * surfaceMotion.Length + 0.02), name + ": moves as the surface near it");
                moved = Math.Max(moved, toothMotion.Length);
            }
            Assert.That(moved, Is.GreaterThan(0.2), "the jaw's drop (surprise) carries the tooth");
        }
    }
}
