using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The skin of the sample face as a function of direction: an ellipsoid that becomes a neck
    /// below the jaw, with broad bumps for brows, eye sockets, nose, cheekbones, lips and chin.
    /// Every bump is several grid lines wide, so vertex normals vary smoothly (a narrow ridge
    /// across the head is what drew a shading band on the older sample).
    /// </summary>
    public static class SampleFaceSurface
    {
        public static Vec3 Direction(double theta, double phi) =>
            new Vec3(Math.Sin(theta) * Math.Sin(phi), Math.Cos(theta), Math.Sin(theta) * Math.Cos(phi));

        /// <summary>The skin point at polar angle θ and azimuth φ; <paramref name="offset"/> is
        /// added to the radial profile (the lips' roll into the mouth).</summary>
        public static Vec3 Point(SampleFaceProportions p, double theta, double phi, double offset = 0)
        {
            var d = Direction(theta, phi);
            double u = d.X, v = d.Y, front = Math.Max(0, d.Z);
            double r = 1 + offset + front * Features(p, u, v);
            // Below the jaw the ellipsoid turns into a neck (a cylinder set a little back).
            double neck = Smooth((theta - 0.70 * Math.PI) / (0.15 * Math.PI));
            double rho = Lerp(r * Math.Sin(theta), p.NeckRadius, neck);
            double y = Lerp(r * Math.Cos(theta), -0.65 - 0.55 * (theta - 0.70 * Math.PI) / (0.30 * Math.PI), neck);
            double taper = 1 - p.JawTaper * Smooth((-v - 0.1) / 0.5);
            return p.Size * new Vec3(p.Width * taper * rho * Math.Sin(phi), p.Height * y, p.Depth * (rho * Math.Cos(phi) - 0.10 * neck));
        }

        /// <summary>The radial bumps, in fractions of the head's radius.</summary>
        static double Features(SampleFaceProportions p, double u, double v)
        {
            double ex = p.EyeSpacing, ey = p.EyeHeight;
            double brows = p.Brow * 0.035 * (G(u - ex, v - ey - 0.14, 0.19, 0.06) + G(u + ex, v - ey - 0.14, 0.19, 0.06))
                           + 0.02 * G(u, v - 0.5, 0.35, 0.2);
            double sockets = -0.05 * (G(u - ex, v - ey, 0.17, 0.10) + G(u + ex, v - ey, 0.17, 0.10));
            double bridge = 0.05 * Math.Exp(-(u * u) / (0.065 * 0.065)) * Smooth((v + 0.17) / 0.12) * Smooth((ey + 0.02 - v) / 0.1)
                            * (0.4 + 0.6 * Smooth((ey - v) / 0.3));
            double nose = p.Nose * (bridge + 0.055 * G(u, v + 0.10, 0.08, 0.075)
                          + 0.03 * (G(u - 0.075, v + 0.125, 0.05, 0.05) + G(u + 0.075, v + 0.125, 0.05, 0.05)));
            double cheekbones = p.Cheekbones * 0.035 * (G(u - 0.40, v - 0.05, 0.14, 0.10) + G(u + 0.40, v - 0.05, 0.14, 0.10));
            double lips = p.Lips * 0.045 * G(u, v - p.MouthHeight, p.MouthHalfWidth, 0.07);
            double chin = p.Chin * 0.05 * G(u, v + 0.68, 0.13, 0.08);
            return brows + sockets + nose + cheekbones + lips + chin;
        }

        /// <summary>An anisotropic Gaussian bump.</summary>
        public static double G(double x, double y, double sx, double sy) => Math.Exp(-(x * x) / (sx * sx) - (y * y) / (sy * sy));

        public static double Smooth(double t)
        {
            t = Math.Max(0, Math.Min(1, t));
            return t * t * (3 - 2 * t);
        }

        static double Lerp(double a, double b, double t) => a + (b - a) * t;
    }
}
