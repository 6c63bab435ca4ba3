using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Issue 8: each shape moves only where the template's shape moves. Per shape, on targets of
    /// another topology: the share of target area moving by more than 5% of the shape's largest
    /// displacement is at most 1.25× the template's share (the template's motion read at the target's
    /// vertices), and where the template is still (its motion at most 1% of its largest) the target
    /// moves by at most 2% of the shape's largest.
    /// </summary>
    public class LocalityTests
    {
        public const double ShareRatioBound = 1.25;
        public const double StillRegionBound = 0.02;

        static readonly ObjMesh Source = Procedural.SourceNeutral();
        static readonly List<Vec3[]> Shapes = Procedural.SourceShapes();

        /// <summary>The figures of every shape, printed; with <paramref name="bound"/> also asserted.</summary>
        public static List<LocalityFigures> Figures(TransferResult result, Vec3[] target, int[] triangles, Vec3[] source,
                                                    IReadOnlyList<Vec3[]> shapes, VertexCorrespondence vertices, SimilarityTransform align,
                                                    IReadOnlyList<string> names, string label)
        {
            var list = new List<LocalityFigures>();
            for (int e = 0; e < shapes.Count; e++)
            {
                var template = Locality.TemplateMotion(vertices, source, shapes[e], align);
                var f = LocalityMeasure.Measure(result.Shapes[e], target, triangles, template);
                list.Add(f);
                TestContext.WriteLine(FormattableString.Invariant(
                    $"{label} {names[e],-16} moving share {100 * f.MovingShare,6:F2}% (template {100 * f.TemplateMovingShare,6:F2}%, ratio {f.Ratio:F3}); still-region max {100 * f.StillRegionMax:F3}%"));
            }
            return list;
        }

        public static void AssertBounds(List<LocalityFigures> figures, IReadOnlyList<string> names)
        {
            for (int e = 0; e < figures.Count; e++)
            {
                Assert.That(figures[e].Ratio, Is.LessThanOrEqualTo(ShareRatioBound), names[e] + ": moving area against the template's");
                Assert.That(figures[e].StillRegionMax, Is.LessThanOrEqualTo(StillRegionBound), names[e] + ": largest displacement where the template is still");
            }
        }

        static TransferResult Run(TransferInput input, bool locality, bool pin = true) =>
            DeformationTransfer.Run(input, new TransferOptions { Locality = locality, Pin = pin });

        /// <summary>The sample's target head (other proportions) at another tessellation (40 × 56).</summary>
        static ObjMesh OtherHead() => SampleHead.Neutral(SampleHead.TargetProportions.WithResolution(40, 56, 8, 12), "t40");

        [Test]
        public void SampleHeadOntoOtherProportionsAndTessellationMovesOnlyWhereTheTemplateMoves()
        {
            var target = OtherHead();
            var c = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, target.Positions, target.Triangles,
                                               Procedural.OtherTessellationMarkers(), "markers");
            var input = new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = target.Positions, TargetTriangles = target.Triangles,
            }.Through(c);
            var before = Run(input, false);
            Figures(before, target.Positions, target.Triangles, Source.Positions, Shapes, c.Vertices, c.Alignment, SampleHead.ExpressionNames, "off");
            var after = Run(input, true);
            var figures = Figures(after, target.Positions, target.Triangles, Source.Positions, Shapes, c.Vertices, c.Alignment, SampleHead.ExpressionNames, "on ");
            AssertBounds(figures, SampleHead.ExpressionNames);
            for (int e = 0; e < Shapes.Count; e++) MeshAssert.AllFinite(after.Shapes[e], SampleHead.ExpressionNames[e]);
        }

        /// <summary>
        /// The face of <paramref name="head"/>: its vertices in front (z above half its largest z),
        /// within 0.6 of its half-width of the middle and below 0.45 of its height above the middle
        /// (the sample's shapes all but vanish on the forehead and the sides, so a wider mask would
        /// have vertices that no shape moves), and the triangles among them, renumbered; the eyes
        /// are kept whole.
        /// <paramref name="index"/>: the mask's index of each head vertex (−1: cut off).
        /// </summary>
        public static ObjMesh Mask(ObjMesh head, out int[] index)
        {
            double maxX = head.Positions.Max(p => Math.Abs(p.X)), maxY = head.Positions.Max(p => p.Y), maxZ = head.Positions.Max(p => p.Z);
            bool InFace(Vec3 p) => p.Z > 0.5 * maxZ && Math.Abs(p.X) < 0.6 * maxX && p.Y < 0.45 * maxY;
            var piece = MeshAdjacency.Pieces(head.VertexCount, head.Triangles, null, out _);
            var map = Enumerable.Repeat(-1, head.VertexCount).ToArray();
            index = map;
            var positions = new List<Vec3>();
            for (int v = 0; v < head.VertexCount; v++)
                if (piece[v] != 0 || InFace(head.Positions[v])) { map[v] = positions.Count; positions.Add(head.Positions[v]); }
            var faces = new List<int[]>();
            for (int t = 0; t < head.TriangleCount; t++)
            {
                var f = new[] { head.Triangles[3 * t], head.Triangles[3 * t + 1], head.Triangles[3 * t + 2] };
                if (f.All(v => map[v] >= 0)) faces.Add(f.Select(v => map[v]).ToArray());
            }
            return ObjMesh.FromFaces("mask", positions, faces);
        }

        /// <summary><paramref name="c"/> (onto the whole head) restricted to the mask: the mask's
        /// own pairs and vertex samples, so that the mask and the head differ only by the cut.</summary>
        static MeshCorrespondence Restrict(MeshCorrespondence c, ObjMesh head, ObjMesh mask, int[] index)
        {
            var triangle = new int[head.TriangleCount];
            int k = 0;
            for (int t = 0; t < head.TriangleCount; t++)
            {
                bool kept = index[head.Triangles[3 * t]] >= 0 && index[head.Triangles[3 * t + 1]] >= 0 && index[head.Triangles[3 * t + 2]] >= 0;
                triangle[t] = kept ? k++ : -1;
            }
            Assert.That(k, Is.EqualTo(mask.TriangleCount));
            var src = new List<int>();
            var dst = new List<int>();
            var wt = new List<double>();
            for (int p = 0; p < c.Map.Count; p++)
                if (triangle[c.Map.Target[p]] >= 0) { src.Add(c.Map.Source[p]); dst.Add(triangle[c.Map.Target[p]]); wt.Add(c.Map.Weight[p]); }
            var start = new List<int> { 0 };
            var sv = new List<int>();
            var sw = new List<double>();
            var head2 = new int[mask.VertexCount];
            for (int v = 0; v < head.VertexCount; v++) if (index[v] >= 0) head2[index[v]] = v;
            for (int m = 0; m < mask.VertexCount; m++)
            {
                int v = head2[m];
                for (int e = c.Vertices.Start[v]; e < c.Vertices.Start[v + 1]; e++) { sv.Add(c.Vertices.SourceVertex[e]); sw.Add(c.Vertices.Weight[e]); }
                start.Add(sv.Count);
            }
            return new MeshCorrespondence
            {
                Alignment = c.Alignment,
                Map = new TriangleMap(src.ToArray(), dst.ToArray(), wt.ToArray(), c.Map.SourceTriangleCount, mask.TriangleCount),
                Vertices = new VertexCorrespondence(start.ToArray(), sv.ToArray(), sw.ToArray()),
                DeformedSource = c.DeformedSource,
            };
        }

        [Test]
        public void FaceMaskWithNoStillVertexMovesOnlyWhereTheTemplateMovesAndDoesNotDrift()
        {
            var head = OtherHead();
            var mask = Mask(head, out var index);
            var cHead = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, head.Positions, head.Triangles,
                                                   Procedural.OtherTessellationMarkers(), "markers");
            var c = Restrict(cHead, head, mask, index);
            var input = new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = mask.Positions, TargetTriangles = mask.Triangles,
            }.Through(c);
            // Nothing held but one anchor per piece (pinning off), as on a mask where every vertex
            // moves in some shape.
            var before = Run(input, false, pin: false);
            TestContext.WriteLine($"mask: {mask.VertexCount} vertices, {before.PinnedCount} pinned, {before.AnchorCount} anchors");
            Assert.That(before.PinnedCount, Is.Zero, "nothing held but the anchors");
            Figures(before, mask.Positions, mask.Triangles, Source.Positions, Shapes, c.Vertices, c.Alignment, SampleHead.ExpressionNames, "off");
            var after = Run(input, true, pin: false);
            var figures = Figures(after, mask.Positions, mask.Triangles, Source.Positions, Shapes, c.Vertices, c.Alignment, SampleHead.ExpressionNames, "on ");
            AssertBounds(figures, SampleHead.ExpressionNames);

            // Drift: the mask's moving region against the same region of the whole head's transfer
            // through the same correspondence (the head holds its still back and does not drift).
            var whole = Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = Shapes,
                TargetNeutral = head.Positions, TargetTriangles = head.Triangles,
            }.Through(cHead), true);
            var drift = new double[Shapes.Count];
            var driftOff = new double[Shapes.Count];
            for (int e = 0; e < Shapes.Count; e++)
            {
                var reference = whole.Shapes[e];
                double largest = reference.Zip(head.Positions, (a, b) => (a - b).Length).Max();
                double driftBefore = 0, driftAfter = 0;
                int count = 0;
                for (int v = 0; v < head.VertexCount; v++)
                {
                    int m = index[v];
                    if (m < 0 || (reference[v] - head.Positions[v]).Length < LocalityMeasure.MovingShare * largest) continue;
                    driftBefore += (before.Shapes[e][m] - reference[v]).Length;
                    driftAfter += (after.Shapes[e][m] - reference[v]).Length;
                    count++;
                }
                driftBefore /= count * largest;
                driftAfter /= count * largest;
                TestContext.WriteLine(FormattableString.Invariant(
                    $"{SampleHead.ExpressionNames[e],-10} moving region against the whole head: mean {100 * driftBefore:F3}% off, {100 * driftAfter:F3}% on"));
                drift[e] = driftAfter;
                driftOff[e] = driftBefore;
            }
            // The rigid part of the drift is removed; what remains is the cut's non-rigid effect on
            // the least squares (measured 2.2–5.3% on, 3.0–7.7% off): bounded, and never worse.
            for (int e = 0; e < Shapes.Count; e++)
            {
                Assert.That(drift[e], Is.LessThan(MaskDriftBound), SampleHead.ExpressionNames[e] + ": the mask's moving region drifts");
                Assert.That(drift[e], Is.LessThanOrEqualTo(driftOff[e] + 1e-3), SampleHead.ExpressionNames[e] + ": locality makes the moving region worse");
            }
        }

        const double MaskDriftBound = 0.06;

        [Test]
        public void SameTopologyOntoTheSourceItselfIsUnchanged()
        {
            // d = t where the target is the source: locality leaves the exact answer exact.
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, Source.Positions));
            for (int e = 0; e < Shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], Shapes[e], 1e-6, SampleHead.ExpressionNames[e]);
        }

        [Test]
        public void OffGivesTheSolveAndOnIsTheDefault()
        {
            Assert.That(new TransferOptions().Locality, Is.True);
            Assert.That(CommandLine.ParseGenerate(new[] { "--no-locality" }).Locality, Is.False);
            Assert.That(CommandLine.ParseGenerate(new string[0]).Locality, Is.True);
            Assert.That(CommandLine.GenerateUsage, Does.Contain("--no-locality"));
        }

        [Test]
        public void BestRotationRecoversARotation()
        {
            var random = new Random(3);
            for (int trial = 0; trial < 20; trial++)
            {
                var axis = new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, random.NextDouble() - 0.5).Normalized();
                double angle = (random.NextDouble() - 0.5) * 2 * Math.PI;
                double c = Math.Cos(angle), s = Math.Sin(angle), t = 1 - c;
                var r0 = new Mat3(t * axis.X * axis.X + c, t * axis.X * axis.Y - s * axis.Z, t * axis.X * axis.Z + s * axis.Y,
                                  t * axis.X * axis.Y + s * axis.Z, t * axis.Y * axis.Y + c, t * axis.Y * axis.Z - s * axis.X,
                                  t * axis.X * axis.Z - s * axis.Y, t * axis.Y * axis.Z + s * axis.X, t * axis.Z * axis.Z + c);
                Mat3 cov = Mat3.Zero, spread = Mat3.Zero;
                for (int i = 0; i < 10; i++)
                {
                    var q = new Vec3(random.NextDouble() - 0.5, random.NextDouble() - 0.5, 0.1 * (random.NextDouble() - 0.5));
                    cov += Mat3.Outer(r0 * q, q);
                    spread += Mat3.Outer(q, q);
                }
                var r = Locality.BestRotation(cov, spread);
                for (int i = 0; i < 3; i++)
                    for (int j = 0; j < 3; j++)
                        Assert.That(r[i, j], Is.EqualTo(r0[i, j]).Within(1e-9), $"trial {trial}");
            }
            // Points on a line fix no rotation: the identity.
            var line = Mat3.Outer(new Vec3(1, 0, 0), new Vec3(1, 0, 0));
            Assert.That(Locality.BestRotation(line, line)[0, 0], Is.EqualTo(1));
        }

        [Test]
        public void WeightIsASmoothStep()
        {
            Assert.That(Locality.Weight(0, 0.01, 0.05), Is.EqualTo(0));
            Assert.That(Locality.Weight(0.01, 0.01, 0.05), Is.EqualTo(0));
            Assert.That(Locality.Weight(0.03, 0.01, 0.05), Is.EqualTo(0.5).Within(1e-12));
            Assert.That(Locality.Weight(0.05, 0.01, 0.05), Is.EqualTo(1));
            Assert.That(Locality.Weight(1, 0.01, 0.05), Is.EqualTo(1));
        }
    }
}
