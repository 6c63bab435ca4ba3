using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The skin: the head grid (a crown vertex, then rings of quads down to the open bottom of the
    /// neck) with three slits cut between rings: the two eyes' openings and the mouth. Near a slit
    /// the rings are pushed apart along the slit's profile (an almond for the eyes, a line for the
    /// lips), and the eyelids are laid onto a sphere just outside their eyeball.
    /// </summary>
    public static class SampleFaceHead
    {
        /// <summary>How fast the opening's push fades, in rings away from the slit.</summary>
        const double OpeningFalloffRings = 4.0;
        /// <summary>The mouth's half opening at rest (radians of θ): the lips just parted.</summary>
        const double MouthRestOpening = 0.002;
        /// <summary>How far the lips' edge rolls into the mouth, in fractions of the head's radius.</summary>
        const double LipRoll = 0.012;

        public static void Add(SampleFaceMesh m)
        {
            var p = m.Proportions;
            var theta = SampleFaceGrid.RingAngles(p.Rings);
            var phi = SampleFaceGrid.SegmentAngles(p.Segments);
            int half = p.Segments / 2;
            double Phi(int c) => phi[((c % p.Segments) + p.Segments + half) % p.Segments];
            for (int side = -1; side <= 1; side += 2)
                m.Eyes[SampleFaceMesh.EyeIndex(side)] = Slit(theta, Phi, half, side * p.EyeSpacing, p.EyeHeight, p.EyeHalfWidth);
            m.Mouth = Slit(theta, Phi, half, 0, p.MouthHeight, p.MouthHalfWidth);
            for (int side = -1; side <= 1; side += 2) m.EyeCenters[SampleFaceMesh.EyeIndex(side)] = SampleFaceEyes.Center(p, side);

            m.Vertices.Add(Vertex(m, theta, Phi, 0, 0));
            for (int r = 1; r <= p.Rings; r++)
                for (int s = 0; s < p.Segments; s++)
                    m.Vertices.Add(Vertex(m, theta, Phi, r, s < half ? s : s - p.Segments));

            // UVs: a (Segments + 1) × (Rings + 1) grid, so the seam at the back has its own UVs while
            // positions are shared (a UV seam must not split vertices).
            int uv0 = m.TexCoords.Count / 2;
            for (int r = 0; r <= p.Rings; r++)
                for (int s = 0; s <= p.Segments; s++) { m.TexCoords.Add(s / (double)p.Segments); m.TexCoords.Add(1 - r / (double)p.Rings); }
            int T(int r, int s) => uv0 + r * (p.Segments + 1) + s;
            int Signed(int s) => s < half ? s : s - p.Segments;
            for (int s = 0; s < p.Segments; s++)
            {
                m.Faces.Add(new[] { 0, m.Skin(1, Signed(s)), m.Skin(1, Signed(s) + 1) });
                m.FaceTexCoords.Add(new[] { T(0, s), T(1, s), T(1, s + 1) });
            }
            for (int r = 1; r < p.Rings; r++)
                for (int s = 0; s < p.Segments; s++)
                {
                    int c = Signed(s);
                    if (m.Mouth.Cuts(r, c) || m.Eyes[0].Cuts(r, c) || m.Eyes[1].Cuts(r, c)) continue;
                    m.Faces.Add(new[] { m.Skin(r, c), m.Skin(r + 1, c), m.Skin(r + 1, c + 1), m.Skin(r, c + 1) });
                    m.FaceTexCoords.Add(new[] { T(r, s), T(r + 1, s), T(r + 1, s + 1), T(r, s + 1) });
                }
        }

        /// <summary>The slit at face coordinates (u, v) of half width w: between the ring just
        /// above v and the one below, over the segments whose u lies within w.</summary>
        static SampleFaceSlit Slit(double[] theta, Func<int, double> phi, int half, double u, double v, double w)
        {
            int ring = 1;
            while (ring + 1 < theta.Length - 1 && Math.Cos(theta[ring + 1]) >= v) ring++;
            double sinT = Math.Sin(0.5 * (theta[ring] + theta[ring + 1]));
            int first = int.MaxValue, last = int.MinValue;
            for (int c = -half; c < half; c++)
            {
                if (Math.Cos(phi(c)) <= 0 || Math.Abs(sinT * Math.Sin(phi(c)) - u) > w) continue;
                first = Math.Min(first, c);
                last = Math.Max(last, c);
            }
            if (last - first < 3) throw new ArgumentException("the sample face's tessellation is too coarse for its eyes or mouth");
            return new SampleFaceSlit { Ring = ring, First = first, Last = last, CenterU = u, HalfWidth = w };
        }

        static SampleFaceVertex Vertex(SampleFaceMesh m, double[] theta, Func<int, double> phi, int r, int c)
        {
            var p = m.Proportions;
            double t = theta[r], f = phi(c);
            double u0 = Math.Sin(t) * Math.Sin(f);
            double shift = Opening(m.Mouth, r, u0, MouthRestOpening);
            foreach (var eye in m.Eyes) shift += Opening(eye, r, u0, p.EyeOpening / 2);
            t = Math.Max(0, Math.Min(Math.PI, t + shift));
            var d = SampleFaceSurface.Direction(t, f);
            bool lipEdge = r == m.Mouth.Ring || r == m.Mouth.Ring + 1;
            var position = SampleFaceSurface.Point(p, t, f, lipEdge ? -LipRoll * m.Mouth.Profile(u0) : 0);
            position = SampleFaceEyes.OntoEyelids(m, position, d);
            return new SampleFaceVertex
            {
                Position = position, Part = SampleFacePart.Skin, U = d.X, V = d.Y, Direction = d, Ring = r, Column = c,
                BelowMouth = r > m.Mouth.Ring,
            };
        }

        /// <summary>How far ring r moves away from the slit (negative: up, toward the crown).</summary>
        static double Opening(SampleFaceSlit slit, int r, double u, double halfOpening)
        {
            double amount = halfOpening * slit.Profile(u);
            if (amount == 0) return 0;
            return r <= slit.Ring ? -amount * Math.Exp(-(slit.Ring - r) / OpeningFalloffRings)
                                  : amount * Math.Exp(-(r - slit.Ring - 1) / OpeningFalloffRings);
        }
    }
}
