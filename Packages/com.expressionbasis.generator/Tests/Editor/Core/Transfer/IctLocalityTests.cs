using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>Issue 8's locality bounds (<see cref="LocalityTests"/>) on the ICT face onto a
    /// re-tessellated copy of itself and of an identity mix (identity000–009), with the 68
    /// landmarks as markers. Skipped where ../shared/data is absent.</summary>
    [Category("ICT")]
    public class IctLocalityTests
    {
        /// <summary>Every expression of the kit (57): with all of them the face piece has almost no
        /// vertex that no shape moves, as a face mask.</summary>
        static string[] Names(string ict) => Directory.GetFiles(ict, "*.obj").Select(Path.GetFileNameWithoutExtension)
            .Where(n => n != "generic_neutral_mesh" && !n.StartsWith("identity")).OrderBy(n => n, System.StringComparer.Ordinal).ToArray();

        [Test]
        public void RetessellatedFaceMovesOnlyWhereTheTemplateMoves() => Check(identityMix: false);

        [Test]
        public void RetessellatedIdentityMixMovesOnlyWhereTheTemplateMoves() => Check(identityMix: true);

        /// <summary>The whole ICT head (17 parts, 56 pieces) onto the identity mix, same topology,
        /// all 57 expressions: the bounds, and the time locality adds to the transfer.</summary>
        [Test]
        public void IdentityMixHeadMovesOnlyWhereTheTemplateMoves()
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var names = Names(ict);
            var shapes = names.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var target = IctTarget.Build(ict).Positions;
            var input = new TransferInput
            {
                SourceNeutral = full.Positions, SourceTriangles = full.Triangles, SourceShapes = shapes,
                TargetNeutral = target, TargetTriangles = full.Triangles,
            };
            var identity = VertexCorrespondence.Identity(target.Length);
            var before = DeformationTransfer.Run(input, new TransferOptions { Locality = false });
            TestContext.WriteLine($"{names.Length} shapes; {before.PinnedCount} of {target.Length} vertices pinned, {before.AnchorCount} anchors");
            LocalityTests.Figures(before, target, full.Triangles, full.Positions, shapes, identity, before.Alignment, names, "off");
            var after = DeformationTransfer.Run(input, new TransferOptions { Locality = true });
            var figures = LocalityTests.Figures(after, target, full.Triangles, full.Positions, shapes, identity, after.Alignment, names, "on ");
            foreach (var run in new[] { before, after })
                TestContext.WriteLine(string.Join(", ", run.Timings.Select(t => $"{t.Key} {t.Value:F3} s")) + $"; total {run.Timings.Sum(t => t.Value):F2} s");
            // The time locality adds, against the transfer without it: the best of three runs each
            // (the cores are shared), measured on the same machine in the same test.
            double withOut = double.MaxValue, with = double.MaxValue, locality = double.MaxValue;
            for (int i = 0; i < 3; i++)
            {
                var off = DeformationTransfer.Run(input, new TransferOptions { Locality = false });
                var on = DeformationTransfer.Run(input, new TransferOptions { Locality = true });
                withOut = System.Math.Min(withOut, off.Timings.Sum(t => t.Value));
                with = System.Math.Min(with, on.Timings.Sum(t => t.Value));
                locality = System.Math.Min(locality, on.Timings.Where(t => t.Key == "locality").Sum(t => t.Value));
            }
            TestContext.WriteLine($"transfer (best of 3) {withOut:F2} s without locality, {with:F2} s with; the locality phase {locality:F3} s = {100 * locality / withOut:F1}% of the transfer without it");
            LocalityTests.AssertBounds(figures, names);
        }

        /// <summary>
        /// The ICT face piece alone (a face mask: with all 57 expressions no vertex of it is still,
        /// so nothing holds it but one anchor) onto the identity mix's face, same topology: the
        /// bounds, and its moving region against the same vertices of the whole head's transfer
        /// (which pins its still back), with locality off and on.
        /// </summary>
        [Test]
        public void FaceMaskOfTheIdentityMixDoesNotDrift()
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var names = Names(ict);
            var shapes = names.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var faceShapes = shapes.Select(IctFace.ExtractPositions).ToList();
            var mix = IctTarget.Build(ict).Positions;
            var target = IctFace.ExtractPositions(mix);
            var input = new TransferInput
            {
                SourceNeutral = face.Positions, SourceTriangles = face.Triangles, SourceShapes = faceShapes,
                TargetNeutral = target, TargetTriangles = face.Triangles,
            };
            var identity = VertexCorrespondence.Identity(target.Length);
            var before = DeformationTransfer.Run(input, new TransferOptions { Locality = false });
            TestContext.WriteLine($"face mask: {before.PinnedCount} of {target.Length} vertices pinned, {before.AnchorCount} anchors");
            LocalityTests.Figures(before, target, face.Triangles, face.Positions, faceShapes, identity, before.Alignment, names, "off");
            var after = DeformationTransfer.Run(input, new TransferOptions { Locality = true });
            var figures = LocalityTests.Figures(after, target, face.Triangles, face.Positions, faceShapes, identity, after.Alignment, names, "on ");
            LocalityTests.AssertBounds(figures, names);

            var whole = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = full.Positions, SourceTriangles = full.Triangles, SourceShapes = shapes,
                TargetNeutral = mix, TargetTriangles = full.Triangles,
            }, new TransferOptions { Locality = true });
            double worstOff = 0, worstOn = 0, sumOff = 0, sumOn = 0;
            for (int e = 0; e < names.Length; e++)
            {
                var reference = whole.Shapes[e];
                double largest = Enumerable.Range(0, target.Length).Max(v => (reference[v] - mix[v]).Length);
                double off = 0, on = 0;
                int count = 0;
                for (int v = 0; v < target.Length; v++)
                {
                    if ((reference[v] - mix[v]).Length < LocalityMeasure.MovingShare * largest) continue;
                    off += (before.Shapes[e][v] - reference[v]).Length;
                    on += (after.Shapes[e][v] - reference[v]).Length;
                    count++;
                }
                off /= count * largest;
                on /= count * largest;
                sumOff += off;
                sumOn += on;
                worstOff = System.Math.Max(worstOff, off);
                worstOn = System.Math.Max(worstOn, on);
                TestContext.WriteLine($"{names[e],-16} moving region against the whole head: mean {100 * off:F3}% off, {100 * on:F3}% on");
            }
            TestContext.WriteLine($"moving region against the whole head, over the shapes: average {100 * sumOff / names.Length:F3}% off, {100 * sumOn / names.Length:F3}% on; worst {100 * worstOff:F3}% off, {100 * worstOn:F3}% on");
            Assert.That(sumOn, Is.LessThanOrEqualTo(sumOff), "locality makes the mask's moving region drift more");
        }

        static void Check(bool identityMix)
        {
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var names = Names(ict);
            var shapes = names.Select(n => IctFace.ExtractPositions(ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions)).ToList();
            var targetFace = identityMix ? IctFace.Extract(IctTarget.Build(ict), "mix") : face;
            var retessellated = IctFace.Retessellate(targetFace, 7, out var permutation);
            var target = retessellated.Positions;
            var markers = IctFace.Landmarks(ict, permutation);
            var c = MeshCorrespondence.Compute(face.Positions, face.Triangles, target, retessellated.Triangles, markers, "landmarks");
            var input = new TransferInput
            {
                SourceNeutral = face.Positions, SourceTriangles = face.Triangles, SourceShapes = shapes,
                TargetNeutral = target, TargetTriangles = retessellated.Triangles,
            }.Through(c);
            var before = DeformationTransfer.Run(input, new TransferOptions { Locality = false });
            TestContext.WriteLine($"{names.Length} shapes; {before.PinnedCount} of {target.Length} vertices pinned, {before.AnchorCount} anchors");
            LocalityTests.Figures(before, target, retessellated.Triangles, face.Positions, shapes, c.Vertices, c.Alignment, names, "off");
            var clock = Stopwatch.StartNew();
            var after = DeformationTransfer.Run(input, new TransferOptions { Locality = true });
            double seconds = clock.Elapsed.TotalSeconds;
            var figures = LocalityTests.Figures(after, target, retessellated.Triangles, face.Positions, shapes, c.Vertices, c.Alignment, names, "on ");
            // The template's own share, on its own mesh (the reference above reads it at the target's vertices).
            var sourceArea = Locality.VertexAreas(face.Positions, face.Triangles);
            for (int e = 0; e < shapes.Count; e++)
                TestContext.WriteLine($"{names[e],-16} template's share on the template {100 * LocalityMeasure.Share(shapes[e].Select((p, v) => p - face.Positions[v]).ToArray(), sourceArea):F2}%");
            double locality = after.Timings.Where(t => t.Key == "locality").Sum(t => t.Value);
            TestContext.WriteLine($"transfer {seconds:F2} s, of which locality {locality:F3} s ({100 * locality / seconds:F1}%)");
            LocalityTests.AssertBounds(figures, names);
            for (int e = 0; e < shapes.Count; e++) MeshAssert.AllFinite(after.Shapes[e], names[e]);
        }
    }
}
