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
    /// Target triangles beyond the template's reach: a face template onto a whole head. They keep
    /// the neutral, blended over a few rings at the border; nothing far from the template moves.
    /// </summary>
    public class CoverageTests
    {
        /// <summary>The front of the sample head (faces whose vertices all lie in front of
        /// z = 0.35 × the head's depth) and both eyes: a face template.</summary>
        static ObjMesh FaceTemplate(ObjMesh head, out int[] newIndex)
        {
            double cut = 0.35 * 10 * 0.9;
            int headVertices = 2 + 47 * 64;
            var p = head.Positions;
            return SubMesh.Cut(head, f => f[0] >= headVertices || f.All(v => p[v].Z > cut), "face template", out newIndex);
        }

        [Test]
        public void AFaceTemplateLeavesTheBackOfAWholeHeadStill()
        {
            var head = Procedural.SourceNeutral();
            var source = FaceTemplate(head, out var newIndex);
            var shapes = Procedural.SourceShapes().Select(s => SubMesh.Select(s, newIndex)).ToList();
            var target = SampleHead.Neutral(Procedural.OtherTessellation, "whole head");
            var markers = new MarkerSet(Procedural.OtherTessellationMarkers().Pairs
                .Where(m => newIndex[m.Source] >= 0).Select(m => new MarkerPair(newIndex[m.Source], m.Target)));
            Assert.That(markers.Pairs.Count, Is.GreaterThan(12));
            var c = MeshCorrespondence.Compute(source.Positions, source.Triangles, target.Positions, target.Triangles, markers, "markers");
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = source.Positions, SourceTriangles = source.Triangles, SourceShapes = shapes,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c));
            // The same markers with the whole head as the template: how well the face can do.
            var oldIndex = new int[source.VertexCount];
            for (int v = 0; v < newIndex.Length; v++) if (newIndex[v] >= 0) oldIndex[newIndex[v]] = v;
            var wholeMarkers = new MarkerSet(markers.Pairs.Select(m => new MarkerPair(oldIndex[m.Source], m.Target)));
            var wc = MeshCorrespondence.Compute(head.Positions, head.Triangles, target.Positions, target.Triangles, wholeMarkers, "markers");
            var whole = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = head.Positions, SourceTriangles = head.Triangles, SourceShapes = Procedural.SourceShapes(),
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(wc));
            double diagonal = Bounds.Diagonal(target.Positions);
            // The back: behind z = −2 (the template ends at z = 3.15; 5% of the diagonal and three
            // rings of the target's grid are about 4 units).
            var back = Enumerable.Range(0, target.VertexCount).Where(v => target.Positions[v].Z < -2).ToList();
            Assert.That(back.Count, Is.GreaterThan(target.VertexCount / 4));
            var truth = SampleHead.ExpressionNames.Select(e => SampleHead.Expression(Procedural.OtherTessellation, e, e).Positions).ToList();
            var front = Enumerable.Range(0, target.VertexCount).Where(v => target.Positions[v].Z > 5).ToList();
            for (int e = 0; e < shapes.Count; e++)
            {
                string name = SampleHead.ExpressionNames[e];
                var shape = result.Shapes[e];
                MeshAssert.AllFinite(shape, name);
                double motion = back.Max(v => (shape[v] - target.Positions[v]).Length);
                double largest = truth[e].Zip(target.Positions, (a, b) => (a - b).Length).Max();
                double frontMean = front.Average(v => (shape[v] - truth[e][v]).Length) / largest;
                double wholeMean = front.Average(v => (whole.Shapes[e][v] - truth[e][v]).Length) / largest;
                TestContext.WriteLine(FormattableString.Invariant($"{name,-10} back of the head moves {motion / diagonal:E2} × diagonal; the face (z > 5) deviates {100 * frontMean:F3}% of the largest displacement ({100 * wholeMean:F3}% from the whole head)"));
                Assert.That(motion, Is.LessThan(1e-4 * diagonal), name + ": the back of the head");
                // What the template lacks follows it as a light membrane and does not hold it
                // back: measured within 0.1 percentage point of the whole head's (which has its own
                // error, from the markers' spacing). At full weight, surprise gave 3.7%, not 1.2%.
                Assert.That(frontMean, Is.LessThan(1.1 * wholeMean + 0.002), name + ": the face transfers as well as from the whole head");
            }
            TestContext.WriteLine($"{result.UncoveredCount} vertices held beyond the template's reach, {result.IdentityTriangleCount} triangles with an identity term, {c.PropagatedTriangles} propagated");
            Assert.That(result.UncoveredCount, Is.GreaterThan(back.Count / 2));
        }

        [Test]
        public void AHoleInTheFitIsFilledAtFullWeight()
        {
            // A target triangle that no pair covers, surrounded by covered ones, takes its
            // neighbours' partners at weight 1: it is a hole, not the border of the reach.
            var grid = Procedural.Grid(10, Vec3.Zero, 1);
            var mesh = ObjMesh.FromFaces("grid", grid.positions, grid.faces);
            var valid = Enumerable.Repeat(true, mesh.TriangleCount).ToArray();
            var deformed = mesh.Positions.Select(p => p).ToArray();
            // Source: the same grid without its middle quad's triangles (so nothing lands there).
            int middle = 2 * (5 * 10 + 5);
            var sourceValid = valid.Select((v, t) => t != middle && t != middle + 1).ToArray();
            var pieces = new PieceMatching(mesh.VertexCount, mesh.Triangles, mesh.VertexCount, mesh.Triangles, new MarkerSet(new[] { new MarkerPair(0, 0) }));
            var map = TriangleMapBuilder.Build(deformed, mesh.Triangles, sourceValid, mesh.Positions, mesh.Triangles, valid, 1e-3, pieces, 3, out int propagated);
            var covered = new bool[mesh.TriangleCount];
            foreach (int t in map.Target) covered[t] = true;
            Assert.That(covered.All(x => x), "every triangle has a partner");
            Assert.That(map.Weight.All(w => w == 1), "the hole is filled at full weight");
            Assert.That(propagated, Is.EqualTo(2));
        }

        [Test]
        public void TheBorderRingsFallOffAndNothingTravelsFarther()
        {
            // Source: the left two columns of a 10 × 10 grid; target: the whole grid. Rings 1–3 of
            // the uncovered part get partners at 3/4, 1/2, 1/4; the rest none.
            var grid = Procedural.Grid(10, Vec3.Zero, 1);
            var mesh = ObjMesh.FromFaces("grid", grid.positions, grid.faces);
            var valid = Enumerable.Repeat(true, mesh.TriangleCount).ToArray();
            var sourceValid = new bool[mesh.TriangleCount];
            for (int t = 0; t < mesh.TriangleCount; t++) sourceValid[t] = (t / 2) % 10 < 2;
            var pieces = new PieceMatching(mesh.VertexCount, mesh.Triangles, mesh.VertexCount, mesh.Triangles, new MarkerSet(new[] { new MarkerPair(0, 0) }));
            var map = TriangleMapBuilder.Build(mesh.Positions, mesh.Triangles, sourceValid, mesh.Positions, mesh.Triangles, valid, 1e-3, pieces, 3, out _);
            var weight = new double[mesh.TriangleCount];
            for (int p = 0; p < map.Count; p++) weight[map.Target[p]] = Math.Max(weight[map.Target[p]], map.Weight[p]);
            for (int t = 0; t < mesh.TriangleCount; t++)
            {
                int column = (t / 2) % 10;
                Assert.That(weight[t], Is.InRange(0, 1));
                if (column < 2) Assert.That(weight[t], Is.EqualTo(1), $"triangle {t}: covered");
                else if (column >= 4) Assert.That(weight[t], Is.EqualTo(0), $"triangle {t} in column {column}: beyond the rings");
            }
            var distinct = weight.Distinct().OrderBy(w => w).ToArray();
            Assert.That(distinct, Is.EqualTo(new[] { 0, 0.25, 0.5, 0.75, 1 }));

            // A saved map keeps the weights ("pairs.weight"); one without them weighs every pair 1.
            var c = new MeshCorrespondence
            {
                Alignment = SimilarityTransform.Identity, Map = map, Vertices = VertexCorrespondence.Identity(mesh.VertexCount),
                Source = MeshFingerprint.Of(mesh.VertexCount, mesh.Triangles), Target = MeshFingerprint.Of(mesh.VertexCount, mesh.Triangles),
                DeformedSource = mesh.Positions,
            };
            using (var temp = new TempFolder())
            {
                var json = MapFile.ToJson(c);
                System.IO.File.WriteAllText(temp.File("map.json"), json);
                var back = MapFile.Read(temp.File("map.json"), c.Source, c.Target);
                Assert.That(back.Map.Weight, Is.EqualTo(map.Weight));
                int Weights(string text) => System.Text.RegularExpressions.Regex.Matches(text, "\"weight\"").Count;
                Assert.That(Weights(json), Is.EqualTo(2), "pairs.weight and vertices.weight");
                c.Map = new TriangleMap(map.Source, map.Target, null, map.SourceTriangleCount, map.TargetTriangleCount);
                Assert.That(Weights(MapFile.ToJson(c)), Is.EqualTo(1), "every pair weighs 1: no pairs.weight, as maps were");
            }
        }
    }
}
