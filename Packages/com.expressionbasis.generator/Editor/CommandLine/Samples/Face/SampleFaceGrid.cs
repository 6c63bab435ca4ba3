using System;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// Where the head grid's rings and segments lie: a latitude–longitude grid whose lines are
    /// about four times denser over the face than at the back of the head, so a few thousand
    /// vertices give the eyes and lips enough rows and the shading stays smooth. Each spacing is
    /// the inverse of the cumulative density (sampled and inverted numerically: no closed form).
    /// </summary>
    public static class SampleFaceGrid
    {
        const int Samples = 4096;

        /// <summary>Polar angle θ of each ring 0…rings (0 at the crown, π at the bottom of the neck).</summary>
        public static double[] RingAngles(int rings) =>
            Spread(rings, 0, Math.PI, t => 1 + 3.5 * Math.Exp(-Sq((t - 0.53 * Math.PI) / (0.18 * Math.PI))));

        /// <summary>Azimuth φ of each signed segment c = −segments/2 … segments/2 − 1 (index c + segments/2); φ = 0 at the face.</summary>
        public static double[] SegmentAngles(int segments)
        {
            var all = Spread(segments, -Math.PI, Math.PI, t => 1 + 4.5 * Math.Exp(-Sq(t / (0.3 * Math.PI))));
            var phi = new double[segments];
            Array.Copy(all, phi, segments);
            return phi;
        }

        /// <summary>count + 1 values from a to b, spaced so that equal steps hold equal density.</summary>
        static double[] Spread(int count, double a, double b, Func<double, double> density)
        {
            var cdf = new double[Samples + 1];
            for (int i = 1; i <= Samples; i++)
            {
                double t0 = a + (b - a) * (i - 1) / Samples, t1 = a + (b - a) * i / Samples;
                cdf[i] = cdf[i - 1] + 0.5 * (density(t0) + density(t1)) * (t1 - t0);
            }
            var result = new double[count + 1];
            int j = 0;
            for (int k = 0; k <= count; k++)
            {
                double q = cdf[Samples] * k / count;
                while (j < Samples - 1 && cdf[j + 1] < q) j++;
                double f = cdf[j + 1] > cdf[j] ? (q - cdf[j]) / (cdf[j + 1] - cdf[j]) : 0;
                result[k] = a + (b - a) * (j + Math.Max(0, Math.Min(1, f))) / Samples;
            }
            result[0] = a;
            result[count] = b;
            return result;
        }

        static double Sq(double x) => x * x;
    }
}
