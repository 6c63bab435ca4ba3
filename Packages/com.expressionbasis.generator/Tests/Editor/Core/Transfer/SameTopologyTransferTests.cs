using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Exactness of the same-topology transfer: for a target that is a similarity transform of
    /// the source, the least-squares optimum is exactly the transformed expression (the gradients
    /// match exactly and the fixed vertices agree), so outputs must match to round-off.
    /// </summary>
    public class SameTopologyTransferTests
    {
        const double Tolerance = 1e-6; // × bounding-box diagonal, as the issue states

        static readonly ObjMesh Source = Procedural.SourceNeutral();
        static readonly List<Vec3[]> Shapes = Procedural.SourceShapes();

        [TestCase(true)]
        [TestCase(false)]
        public void IdentityTargetReproducesTheSourceExpressions(bool pin)
        {
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, Source.Positions), new TransferOptions { Pin = pin });
            for (int e = 0; e < Shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], Shapes[e], Tolerance, $"expression {e}, pin {pin}");
            // Without pinning every gradient is matched exactly. With it, the sample's Gaussian tails
            // (motions below the 1e-6 × diagonal pin tolerance) are held still, which leaves a small
            // residual by design; the positions above are still within tolerance.
            if (!pin) Assert.That(result.Statistics.Max(s => s.GradientResidual), Is.LessThan(1e-6));
            if (pin) Assert.That(result.PinnedCount, Is.GreaterThan(0), "the sample has vertices no expression moves");
            else Assert.That(result.PinnedCount, Is.EqualTo(0));
        }

        [TestCase(true)]
        [TestCase(false)]
        public void UniformScaleAndTranslationGiveScaledExpressions(bool pin)
        {
            var t = new Vec3(3.5, -2, 10);
            Func<Vec3, Vec3> f = p => 1.7 * p + t;
            var target = Procedural.Map(Source.Positions, f);
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, target), new TransferOptions { Pin = pin });
            Assert.That(result.Alignment.Scale, Is.EqualTo(1.7).Within(1e-9));
            for (int e = 0; e < Shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], Procedural.Map(Shapes[e], f), Tolerance, $"expression {e}, pin {pin}");
        }

        [Test]
        public void RotationUnitAndPlaceAreUndoneByTheAlignment()
        {
            // A Y-up centimetre template onto a Z-up metre character somewhere else.
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0); // 90° about x
            var t = new Vec3(0.2, 1.5, -0.7);
            Func<Vec3, Vec3> f = p => 0.01 * (rx * p) + t;
            var target = Procedural.Map(Source.Positions, f);
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, target));
            Assert.That(result.Alignment.Scale, Is.EqualTo(0.01).Within(1e-12));
            Assert.That(result.Alignment.AxisAngle().degrees, Is.EqualTo(90).Within(1e-6));
            for (int e = 0; e < Shapes.Count; e++)
                MeshAssert.Close(result.Shapes[e], Procedural.Map(Shapes[e], f), Tolerance, $"expression {e}");
        }

        [Test]
        public void WithoutAlignmentARotatedTargetIsNotExact()
        {
            // The control for the test above: the alignment is what makes it exact.
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            var target = Procedural.Map(Source.Positions, p => rx * p);
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, target), new TransferOptions { Align = false });
            double worst = 0;
            for (int e = 0; e < Shapes.Count; e++)
                worst = Math.Max(worst, MeshAssert.MaxDistance(result.Shapes[e], Procedural.Map(Shapes[e], p => rx * p)));
            Assert.That(worst, Is.GreaterThan(1e-3 * Bounds.Diagonal(target)));
        }

        [Test]
        public void TargetOfOtherProportionsGetsFiniteExpressionsThatMove()
        {
            var target = Samples.SampleHead.Neutral(Samples.SampleHead.TargetProportions, "t").Positions;
            var result = DeformationTransfer.Run(Procedural.SameTopology(Source, Shapes, target));
            for (int e = 0; e < Shapes.Count; e++)
            {
                MeshAssert.AllFinite(result.Shapes[e], $"expression {e}");
                double sourceMax = Shapes[e].Zip(Source.Positions, (a, b) => (a - b).Length).Max();
                // The target is about 10% larger: its expressions move a comparable amount.
                Assert.That(result.Statistics[e].MaxDisplacement, Is.InRange(0.5 * sourceMax, 2.0 * sourceMax), $"expression {e}");
            }
        }

        [Test]
        public void PinnedVerticesStayExactlyAtTheTargetNeutral()
        {
            var target = Samples.SampleHead.Neutral(Samples.SampleHead.TargetProportions, "t").Positions;
            var input = Procedural.SameTopology(Source, Shapes, target);
            var result = DeformationTransfer.Run(input);
            var moved = DeformationTransfer.MovedVertices(Source.Positions, Shapes, 1e-6 * Bounds.Diagonal(Source.Positions));
            int still = 0;
            for (int v = 0; v < target.Length; v++)
            {
                if (moved[v]) continue;
                still++;
                for (int e = 0; e < Shapes.Count; e++)
                    Assert.That(result.Shapes[e][v], Is.EqualTo(target[v]), $"vertex {v} in expression {e}");
            }
            Assert.That(still, Is.EqualTo(result.PinnedCount));
        }
    }
}
