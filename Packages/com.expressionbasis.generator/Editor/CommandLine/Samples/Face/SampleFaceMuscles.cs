using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The sample face's basic motions, each as a displacement of every vertex of the neutral:
    /// two rotations (the jaw about its hinge; an eyelid about its eyeball's centre, so it slides
    /// over the eye) and smooth local pulls where a muscle draws the skin (mouth corners, brows,
    /// cheeks, nose, lips). Lengths are fractions of the head's radius.
    /// </summary>
    public static class SampleFaceMuscles
    {
        /// <summary>The jaw's opening angle (radians) at full jawOpen.</summary>
        const double JawAngle = 0.22;

        public static Vec3[] JawOpen(SampleFaceMesh m)
        {
            var p = m.Proportions;
            var hinge = p.Size * new Vec3(0, -0.08 * p.Height, -0.10 * p.Depth);
            return Each(m, x =>
            {
                double w = JawWeight(m, x);
                return w == 0 ? Vec3.Zero : RotateX(x.Position, hinge, -JawAngle * w) - x.Position;
            });
        }

        /// <summary>How much of the jaw's rotation a vertex takes: the lower lip, chin and jaw all of
        /// it, the upper lip and above none, the cheeks beside the mouth a blend, fading toward the
        /// back of the head and down the neck.</summary>
        static double JawWeight(SampleFaceMesh m, SampleFaceVertex x)
        {
            var p = m.Proportions;
            if (x.Part == SampleFacePart.Eyeball) return 0;
            if (x.Part == SampleFacePart.MouthInside) return x.Depth >= 1 ? 0.5 : x.BelowMouth ? 1 : 0;
            double below = SampleFaceSurface.Smooth((p.MouthHeight - x.V) / 0.12 + 0.5);
            // Full weight in the middle of the lips, less toward the corners: the mouth opens as an oval.
            double inMouth = SampleFaceSurface.Smooth(m.Mouth.Profile(x.U) / 0.7);
            double w = x.BelowMouth ? below + (1 - below) * inMouth : below * (1 - inMouth);
            double front = SampleFaceSurface.Smooth((x.Position.Z / (p.Size * p.Depth) + 0.2) / 0.6);
            double neck = SampleFaceSurface.Smooth((x.Position.Y / (p.Size * p.Height) + 1.25) / 0.35);
            return w * front * neck;
        }

        /// <summary>The eyelids of one eye rotating about its centre: the upper lid by
        /// <paramref name="upper"/> and the lower by <paramref name="lower"/> of the opening (they
        /// meet when the two add up to 1; negative values open the eye wider).</summary>
        public static Vec3[] Lids(SampleFaceMesh m, int side, double upper, double lower)
        {
            var slit = m.Eyes[SampleFaceMesh.EyeIndex(side)];
            var center = m.EyeCenters[SampleFaceMesh.EyeIndex(side)];
            var d = new Vec3[m.Vertices.Count];
            for (int c = slit.First; c <= slit.Last; c++)
            {
                double gap = Elevation(m.Vertices[m.Skin(slit.Ring, c)].Position - center)
                           - Elevation(m.Vertices[m.Skin(slit.Ring + 1, c)].Position - center);
                double t = (c - slit.First) / (double)(slit.Last - slit.First);
                gap *= SampleFaceSurface.Smooth(Math.Sin(Math.PI * t) / 0.3);
                // The lids' edges meet exactly when the eye closes: the rotation brings them to the
                // same elevation, this closes what is left (their distances from the centre differ a little).
                int upperEdge = m.Skin(slit.Ring, c), lowerEdge = m.Skin(slit.Ring + 1, c);
                var upperEnd = RotateX(m.Vertices[upperEdge].Position, center, -upper * gap);
                var lowerEnd = RotateX(m.Vertices[lowerEdge].Position, center, lower * gap);
                double meet = Math.Max(0, Math.Min(1, upper + lower));
                var rest = 0.5 * meet * (lowerEnd - upperEnd);
                for (int r = 1; r <= m.Proportions.Rings; r++)
                {
                    double angle = r <= slit.Ring ? -upper * gap * Math.Exp(-(slit.Ring - r) / 1.6)
                                                  : lower * gap * Math.Exp(-(r - slit.Ring - 1) / 1.2);
                    if (Math.Abs(angle) < 1e-9) continue;
                    int v = m.Skin(r, c);
                    d[v] = RotateX(m.Vertices[v].Position, center, angle) - m.Vertices[v].Position;
                    if (v == upperEdge) d[v] += rest;
                    else if (v == lowerEdge) d[v] -= rest;
                }
            }
            return d;
        }

        /// <summary>A mouth corner pulled up, out and back (zygomaticus), raising the cheek.</summary>
        public static Vec3[] Smile(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            var lids = Lids(m, side, 0, 0.15);
            return Each(m, (x, i) => lids[i] + p.Size * Fade(x) * (
                Corner(m, x, side) * new Vec3(side * 0.04, 0.05, -0.02)
                + G(x.U - side * 0.30, x.V - p.MouthHeight - 0.24, 0.13, 0.11) * new Vec3(0, 0.02, 0.012)));
        }

        /// <summary>A mouth corner pulled down (depressor anguli oris), the lower lip with it.</summary>
        public static Vec3[] Frown(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            return Each(m, x => p.Size * Fade(x) * (
                Corner(m, x, side) * new Vec3(side * 0.012, -0.05, -0.006)
                + G(x.U - side * 0.08, x.V - p.MouthHeight + 0.05, 0.08, 0.05) * new Vec3(0, -0.012, 0)));
        }

        /// <summary>Both inner brows raised (frontalis, inner part).</summary>
        public static Vec3[] BrowInnerUp(SampleFaceMesh m)
        {
            var p = m.Proportions;
            double y = p.EyeHeight + 0.14;
            return Each(m, x => p.Size * Fade(x) * (
                (G(x.U - 0.12, x.V - y, 0.09, 0.08) + G(x.U + 0.12, x.V - y, 0.09, 0.08)) * new Vec3(0, 0.045, 0.004)
                + G(x.U, x.V - 0.5, 0.2, 0.12) * new Vec3(0, 0.012, 0)));
        }

        /// <summary>A brow drawn down and in (corrugator, procerus).</summary>
        public static Vec3[] BrowDown(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            return Each(m, x => p.Size * Fade(x) * G(x.U - side * 0.24, x.V - p.EyeHeight - 0.13, 0.14, 0.07) * new Vec3(-side * 0.018, -0.04, 0.006));
        }

        /// <summary>A brow's outer end raised (frontalis, outer part).</summary>
        public static Vec3[] BrowOuterUp(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            return Each(m, x => p.Size * Fade(x) * G(x.U - side * 0.42, x.V - p.EyeHeight - 0.12, 0.10, 0.07) * new Vec3(0, 0.045, 0));
        }

        /// <summary>The lips pushed forward and drawn together (orbicularis oris).</summary>
        public static Vec3[] Pucker(SampleFaceMesh m)
        {
            var p = m.Proportions;
            double mouthY = 0.5 * (m.Vertices[m.Skin(m.Mouth.Ring, 0)].Position.Y + m.Vertices[m.Skin(m.Mouth.Ring + 1, 0)].Position.Y);
            return Each(m, x =>
            {
                double w = Fade(x) * G(x.U, x.V - p.MouthHeight, 1.1 * p.MouthHalfWidth, 0.09);
                return w * new Vec3(-0.45 * x.Position.X, -0.3 * (x.Position.Y - mouthY), 0.06 * p.Size);
            });
        }

        /// <summary>Both cheeks blown out.</summary>
        public static Vec3[] CheekPuff(SampleFaceMesh m)
        {
            var p = m.Proportions;
            return Each(m, x => p.Size * Fade(x) * G(Math.Abs(x.U) - 0.32, x.V - p.MouthHeight - 0.12, 0.13, 0.14)
                                * 0.06 * new Vec3(Math.Sign(x.U) * 0.5, -0.1, 0.85));
        }

        /// <summary>A nostril's wing and the upper lip beside it raised (levator labii superioris).</summary>
        public static Vec3[] NoseSneer(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            return Each(m, x => p.Size * Fade(x) * (
                G(x.U - side * 0.075, x.V + 0.07, 0.05, 0.07) * new Vec3(side * 0.006, 0.04, 0.006)
                + G(x.U - side * 0.07, x.V - p.MouthHeight - 0.04, 0.07, 0.05) * new Vec3(0, 0.016, 0)));
        }

        /// <summary>Weight of a mouth corner's pull.</summary>
        static double Corner(SampleFaceMesh m, SampleFaceVertex x, int side) =>
            G(x.U - side * m.Proportions.MouthHalfWidth, x.V - m.Proportions.MouthHeight, 0.10, 0.08);

        /// <summary>Skin on the front of the head takes a pull whole (the back's u and v repeat the
        /// front's, so it must not); the inside of the mouth less the deeper it lies; eyeballs not at all.</summary>
        static double Fade(SampleFaceVertex x) =>
            x.Part == SampleFacePart.Skin ? SampleFaceSurface.Smooth(x.Direction.Z / 0.3) : x.Part == SampleFacePart.MouthInside ? 1 - x.Depth : 0;

        static double G(double x, double y, double sx, double sy) => SampleFaceSurface.G(x, y, sx, sy);

        /// <summary>Elevation about the x axis: the angle from +z toward +y.</summary>
        static double Elevation(Vec3 d) => Math.Atan2(d.Y, d.Z);

        /// <summary>A point turned about the x axis through <paramref name="center"/> (positive: from +z toward +y).</summary>
        static Vec3 RotateX(Vec3 point, Vec3 center, double angle)
        {
            var d = point - center;
            double c = Math.Cos(angle), s = Math.Sin(angle);
            return center + new Vec3(d.X, d.Y * c + d.Z * s, d.Z * c - d.Y * s);
        }

        static Vec3[] Each(SampleFaceMesh m, Func<SampleFaceVertex, Vec3> f) => Each(m, (x, _) => f(x));

        static Vec3[] Each(SampleFaceMesh m, Func<SampleFaceVertex, int, Vec3> f)
        {
            var d = new Vec3[m.Vertices.Count];
            for (int i = 0; i < d.Length; i++) d[i] = f(m.Vertices[i], i);
            return d;
        }
    }
}
