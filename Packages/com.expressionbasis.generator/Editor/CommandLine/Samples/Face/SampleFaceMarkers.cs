using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// Correspondence markers between two sample faces of any tessellation, from what the
    /// generator knows of both: the corners and middles of the eyes' and mouth's openings, the
    /// pupils, and skin points named by their direction on the head grid (nose, brows, cheeks, chin,
    /// jaw, temples, the back of the head, the neck), each the vertex nearest that direction.
    /// </summary>
    public static class SampleFaceMarkers
    {
        /// <summary>Skin landmarks as face coordinates (u, v) on the front of the head; each side's are mirrored.</summary>
        static readonly (double u, double v)[] Front =
        {
            (0, -0.10), (0, 0.55), (0, 0.36), (0, -0.68), (0, -0.30), (0, -0.56),
            (0.25, 0.55), (0.12, 0.34), (0.30, 0.34), (0.45, 0.30), (0.40, 0.0), (0.30, -0.25),
            (0.075, -0.125), (0.35, -0.55), (0.55, -0.35), (0.62, 0.22), (0.33, 0.15), (0.33, 0.29),
            (0.18, -0.42), (0.12, 0.10), (0.20, -0.62),
        };

        /// <summary>Landmarks elsewhere, as polar angle and azimuth (fractions of π).</summary>
        static readonly (double theta, double phi)[] Around =
        {
            (0.5, 1.0), (0.5, 0.5), (0.5, -0.5), (0.25, 1.0), (0.25, 0.5), (0.25, -0.5), (0.75, 1.0),
            (0.92, 0.0), (0.92, 1.0), (0.92, 0.5), (0.92, -0.5), (0.35, 0.75), (0.35, -0.75),
        };

        public static MarkerSet Between(SampleFaceMesh source, SampleFaceMesh target)
        {
            var set = new MarkerSet();
            var usedSource = new HashSet<int>();
            var usedTarget = new HashSet<int>();
            // A landmark whose nearest vertex another already took is left out (a vertex is marked once).
            void Pair(int s, int t)
            {
                if (usedSource.Contains(s) || usedTarget.Contains(t)) return;
                usedSource.Add(s);
                usedTarget.Add(t);
                set.Pairs.Add(new MarkerPair(s, t));
            }
            Pair(0, 0); // the crown
            foreach (var (a, b) in new[] { (source.Mouth, target.Mouth), (source.Eyes[0], target.Eyes[0]), (source.Eyes[1], target.Eyes[1]) })
                foreach (var (ring, at) in new[] { (0, 0.0), (1, 0.0), (0, 1.0), (1, 1.0), (0, 0.5), (1, 0.5), (0, 0.25), (0, 0.75), (1, 0.25), (1, 0.75) })
                    Pair(source.Skin(a.Ring + ring, Column(a, at)), target.Skin(b.Ring + ring, Column(b, at)));
            for (int i = 0; i < 2; i++) Pair(source.EyeballFirst[i], target.EyeballFirst[i]); // the pupils
            foreach (var (u, v) in Front)
                foreach (int side in u == 0 ? new[] { 1 } : new[] { -1, 1 })
                {
                    var d = new Vec3(side * u, v, Math.Sqrt(Math.Max(0, 1 - u * u - v * v)));
                    Pair(Nearest(source, d), Nearest(target, d));
                }
            foreach (var (theta, phi) in Around)
            {
                var d = SampleFaceSurface.Direction(theta * Math.PI, phi * Math.PI);
                Pair(Nearest(source, d), Nearest(target, d));
            }
            return set;
        }

        /// <summary>The slit's segment at fraction <paramref name="at"/> of its width.</summary>
        static int Column(SampleFaceSlit slit, double at) => slit.First + (int)Math.Round(at * (slit.Last - slit.First));

        static int Nearest(SampleFaceMesh m, Vec3 direction)
        {
            int best = -1;
            double bestDistance = double.MaxValue;
            for (int i = 0; i < m.Vertices.Count; i++)
            {
                var x = m.Vertices[i];
                if (x.Part != SampleFacePart.Skin) continue;
                double d = (x.Direction - direction).LengthSquared;
                if (d < bestDistance) { bestDistance = d; best = i; }
            }
            return best;
        }
    }
}
