using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// Which markers the correspondence holds (<see cref="CorrespondenceOptions.Holds"/>): all of
    /// them, save a suggested one below <see cref="CorrespondenceOptions.MinHeldConfidence"/>. One
    /// pair of the parametric head's markers is put on a wrong vertex (another marker's, across the
    /// head): held, the fitted source passes through it; not held, the surface fit keeps that vertex
    /// on its own part of the head.
    /// </summary>
    public class MarkerHoldTests
    {
        const int Wrong = 20, Elsewhere = 45;

        static (MeshCorrespondence c, Vec3 wrongTarget, double diagonal) Fit(double? confidence, CorrespondenceOptions options = null, TextWriter log = null)
        {
            var source = Procedural.SourceNeutral();
            var target = SampleHead.Neutral(Procedural.OtherTessellation, "other");
            var pairs = Procedural.OtherTessellationMarkers().Pairs.ToList();
            var moved = new MarkerPair(pairs[Wrong].Source, pairs[Elsewhere].Target + 1, "moved", confidence); // beside another marker's vertex (one vertex, one marker)
            pairs[Wrong] = moved;
            options ??= new CorrespondenceOptions();
            var c = CorrespondenceStep.Compute(source.Positions, source.Triangles, target.Positions, target.Triangles,
                                               new MarkerSet(pairs), "markers.json", options, log, null, default);
            return (c, target.Positions[moved.Target], Bounds.Diagonal(target.Positions));
        }

        static double Miss((MeshCorrespondence c, Vec3 wrongTarget, double diagonal) f) =>
            (f.c.DeformedSource[Procedural.OtherTessellationMarkers().Pairs[Wrong].Source] - f.wrongTarget).Length / f.diagonal;

        [Test]
        public void AMarkerWithoutConfidenceOrAConfidentOneIsHeld()
        {
            Assert.That(Miss(Fit(null)), Is.EqualTo(0), "placed by a person");
            Assert.That(Miss(Fit(0.9)), Is.EqualTo(0), "a confident suggestion");
            Assert.That(Miss(Fit(0.1, new CorrespondenceOptions { MinHeldConfidence = 0 })), Is.EqualTo(0), "every marker held with 0");
        }

        [Test]
        public void AnUnsureSuggestionIsNotHeldAndTheLogNamesIt()
        {
            var log = new StringWriter();
            double miss = Miss(Fit(0.1, null, log));
            TestContext.WriteLine($"the unheld marker's source vertex is {100 * miss:F1}% of the diagonal from the wrong target");
            Assert.That(miss, Is.GreaterThan(0.1), "left to the surface fit, the vertex stays on its own part of the head");
            StringAssert.Contains("1 suggested markers with confidence below 0.35 are not held", log.ToString());
            StringAssert.Contains($"{Wrong + 1} \"moved\" (0.10)", log.ToString());
        }
    }
}
