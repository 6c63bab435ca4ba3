using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.SampleFaceTests
{
    /// <summary>The built-in sample face: the parts a transfer needs (separate eyeballs, lids
    /// that close over them, lips that part onto the inside of the mouth), smooth shading, and
    /// expressions that do what their names say.</summary>
    public class SampleFaceTests
    {
        static readonly SampleFaceMesh Face = SampleFace.Build(SampleFaceProportions.Source);
        static readonly ObjMesh Neutral = SampleFace.Neutral(Face, "source_neutral");
        static double EyeRadius => SampleFaceEyes.Radius(Face.Proportions);

        [Test]
        public void HasAFewThousandVerticesInThreePiecesTheEyeballsApart()
        {
            Assert.That(Neutral.VertexCount, Is.InRange(2000, 8000));
            var piece = MeshAdjacency.Pieces(Neutral.VertexCount, Neutral.Triangles, null, out int count);
            Assert.That(count, Is.EqualTo(3), "skin with the inside of the mouth, and two eyeballs");
            Assert.That(piece[Face.EyeballFirst[0]], Is.Not.EqualTo(piece[0]));
            Assert.That(piece[Face.EyeballFirst[1]], Is.Not.EqualTo(piece[Face.EyeballFirst[0]]));
            Assert.That(piece[Face.MouthInsideFirst], Is.EqualTo(piece[0]), "the inside of the mouth continues the lips");
        }

        [Test]
        public void FacesAreConsistentlyOriented()
        {
            var directed = new HashSet<(int, int)>();
            var t = Neutral.Triangles;
            for (int i = 0; i < t.Length; i += 3)
                for (int k = 0; k < 3; k++)
                    Assert.That(directed.Add((t[i + k], t[i + (k + 1) % 3])), Is.True, $"edge {t[i + k]}→{t[i + (k + 1) % 3]} used twice the same way");
        }

        [Test]
        public void ShadingIsSmooth()
        {
            // Adjacent skin triangles never fold sharply: no crease or band for Gouraud shading to
            // show. The lids' and lips' edges (the openings' borders) are edges by nature and left out.
            var p = Neutral.Positions;
            var t = Neutral.Triangles;
            var edgeUses = new Dictionary<(int, int), int>();
            for (int i = 0; i < t.Length; i++)
            {
                int a = t[i], b = t[i % 3 == 2 ? i - 2 : i + 1];
                var key = (Math.Min(a, b), Math.Max(a, b));
                edgeUses[key] = edgeUses.TryGetValue(key, out int n) ? n + 1 : 1;
            }
            var border = new HashSet<int>(edgeUses.Where(e => e.Value == 1 && Face.Vertices[e.Key.Item1].Ring != Face.Proportions.Rings)
                                                  .SelectMany(e => new[] { e.Key.Item1, e.Key.Item2 }));
            var normal = new Vec3[t.Length / 3];
            for (int i = 0; i < normal.Length; i++)
                normal[i] = Vec3.Cross(p[t[3 * i + 1]] - p[t[3 * i]], p[t[3 * i + 2]] - p[t[3 * i]]).Normalized();
            var byEdge = new Dictionary<(int, int), int>();
            double worst = 0;
            string where = "";
            for (int i = 0; i < normal.Length; i++)
                for (int k = 0; k < 3; k++)
                {
                    int a = t[3 * i + k], b = t[3 * i + (k + 1) % 3];
                    if (Enumerable.Range(0, 3).Any(q => Face.Vertices[t[3 * i + q]].Part != SampleFacePart.Skin || border.Contains(t[3 * i + q]))) continue;
                    var key = (Math.Min(a, b), Math.Max(a, b));
                    if (byEdge.TryGetValue(key, out int j))
                    {
                        double angle = Math.Acos(Math.Max(-1, Math.Min(1, Vec3.Dot(normal[i], normal[j])))) * 180 / Math.PI;
                        if (angle > worst) { worst = angle; where = $"edge {a}–{b} (ring {Face.Vertices[a].Ring}, segment {Face.Vertices[a].Column}; eye slit ring {Face.Eyes[1].Ring}, segments {Face.Eyes[1].First}–{Face.Eyes[1].Last})"; }
                    }
                    else byEdge[key] = i;
                }
            // 50°: the eyelid crease, the sharpest fold the face has, is about 45°; a crease or band
            // from a feature narrower than the grid (as on the older sample) or a fold is far more.
            Assert.That(worst, Is.LessThan(50), "largest angle between adjacent skin triangles, degrees, at " + where);
        }

        [Test]
        public void HasTheNamedMotionsAndTheSixEmotions()
        {
            var names = SampleFace.ExpressionNames;
            Assert.That(names, Is.SupersetOf(new[] { "jawOpen", "mouthSmile_L", "mouthSmile_R", "mouthFrown_L", "mouthFrown_R",
                "eyeBlink_L", "eyeBlink_R", "browInnerUp", "browDown_L", "browDown_R", "mouthPucker", "cheekPuff",
                "happiness", "sadness", "anger", "surprise", "disgust", "fear" }));
            Assert.That(names.Distinct().Count(), Is.EqualTo(names.Count));
            double size = Bounds.Diagonal(Neutral.Positions);
            foreach (var e in names)
            {
                var d = SampleFaceExpressions.Displacement(Face, e);
                Assert.That(d.All(v => v.IsFinite), e);
                Assert.That(d.Max(v => v.Length), Is.GreaterThan(0.01 * size), e + " moves the face visibly");
                for (int i = Face.EyeballFirst[0]; i < Face.MouthInsideFirst; i++) Assert.That(d[i].Length, Is.EqualTo(0), e + " leaves the eyeballs");
            }
        }

        [TestCase("eyeBlink_L", 1)]
        [TestCase("eyeBlink_R", -1)]
        public void ABlinkClosesThatEyeOnlyAndTheLidsStayOutsideTheEyeball(string shape, int side)
        {
            var p = SampleFace.Expression(Face, shape);
            var slit = Face.Eyes[SampleFaceMesh.EyeIndex(side)];
            var other = Face.Eyes[SampleFaceMesh.EyeIndex(-side)];
            int middle = (slit.First + slit.Last) / 2;
            double Gap(Vec3[] q, SampleFaceSlit s, int c) => (q[Face.Skin(s.Ring, c)] - q[Face.Skin(s.Ring + 1, c)]).Length;
            var neutral = Face.Vertices.Select(v => v.Position).ToArray();
            Assert.That(Gap(neutral, slit, middle), Is.GreaterThan(0.4 * EyeRadius), "open at rest");
            Assert.That(Gap(p, slit, middle), Is.LessThan(0.02 * EyeRadius), "closed");
            Assert.That(Gap(p, other, (other.First + other.Last) / 2), Is.EqualTo(Gap(neutral, other, (other.First + other.Last) / 2)).Within(1e-9));
            var center = Face.EyeCenters[SampleFaceMesh.EyeIndex(side)];
            double eyeball = Enumerable.Range(Face.EyeballFirst[0], Face.MouthInsideFirst - Face.EyeballFirst[0])
                .Where(i => Face.Vertices[i].Part == SampleFacePart.Eyeball && Face.Vertices[i].Side == side)
                .Max(i => (neutral[i] - center).Length);
            for (int i = 0; i < p.Length; i++)
                if (Face.Vertices[i].Part == SampleFacePart.Skin)
                    Assert.That((p[i] - center).Length, Is.GreaterThan(eyeball), $"skin vertex {i} inside the eyeball");
        }

        [Test]
        public void JawOpenPartsTheLipsOntoTheInsideOfTheMouthAndLeavesTheUpperLip()
        {
            var p = SampleFace.Expression(Face, "jawOpen");
            int upper = Face.Skin(Face.Mouth.Ring, 0), lower = Face.Skin(Face.Mouth.Ring + 1, 0);
            double size = Face.Proportions.Size;
            Assert.That((Face.Vertices[upper].Position - Face.Vertices[lower].Position).Length, Is.LessThan(0.05 * size), "lips nearly together at rest");
            Assert.That((p[upper] - p[lower]).Length, Is.GreaterThan(0.15 * size), "mouth open");
            Assert.That((p[upper] - Face.Vertices[upper].Position).Length, Is.LessThan(0.005 * size), "upper lip stays");
            Assert.That(p[Face.Skin(Face.Proportions.Rings, Face.Proportions.Segments / 2)], Is.EqualTo(Face.Vertices[Face.Skin(Face.Proportions.Rings, Face.Proportions.Segments / 2)].Position), "back of the neck stays");
        }

        [Test]
        public void TheSameTopologyTargetSharesTheSourcesFacesAndTheOtherDoesNot()
        {
            var target = SampleFace.Neutral(SampleFaceProportions.Target, "t");
            Assert.That(target.Triangles, Is.EqualTo(Neutral.Triangles));
            Assert.That(target.Positions.Zip(Neutral.Positions, (a, b) => (a - b).Length).Max(), Is.GreaterThan(0.05 * Bounds.Diagonal(Neutral.Positions)));
            var other = SampleFace.Neutral(SampleFaceProportions.OtherTopology, "o");
            Assert.That(other.VertexCount, Is.Not.EqualTo(Neutral.VertexCount));
        }

        [Test]
        public void OtherTopologyMarkersPairLikePointsOnce()
        {
            var other = SampleFace.Build(SampleFaceProportions.OtherTopology);
            var markers = SampleFaceMarkers.Between(Face, other);
            Assert.That(markers.Pairs.Count, Is.GreaterThanOrEqualTo(40));
            Assert.That(markers.Pairs.Select(m => m.Source).Distinct().Count(), Is.EqualTo(markers.Pairs.Count));
            Assert.That(markers.Pairs.Select(m => m.Target).Distinct().Count(), Is.EqualTo(markers.Pairs.Count));
            foreach (var m in markers.Pairs)
                Assert.That(other.Vertices[m.Target].Part, Is.EqualTo(Face.Vertices[m.Source].Part), $"pair {m.Source}→{m.Target}");
        }
    }
}
