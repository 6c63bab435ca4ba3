using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The eyes: each eyeball a separate piece (a sphere with a cornea's bulge, looking along +z)
    /// set into its socket, and the skin around its opening laid onto a sphere just outside it, so
    /// that eyelids rotating about the eyeball's centre slide over it and can close without
    /// passing through it.
    /// </summary>
    public static class SampleFaceEyes
    {
        /// <summary>How far the eyelids sit outside the eyeball, in eyeball radii (the smooth maximum below adds 0.15 more).</summary>
        const double LidClearance = 0.0;
        /// <summary>How deep the eyeball's centre lies behind the socket's skin, in eyeball radii.</summary>
        const double Depth = 0.5;

        public static double Radius(SampleFaceProportions p) => p.EyeRadius * p.Size;

        /// <summary>The eyeball's centre: behind the skin of the socket (side +1 the character's left).</summary>
        public static Vec3 Center(SampleFaceProportions p, int side)
        {
            double theta = Math.Acos(p.EyeHeight);
            double phi = Math.Asin(side * p.EyeSpacing / Math.Sin(theta));
            return SampleFaceSurface.Point(p, theta, phi) - new Vec3(0, 0, Depth * Radius(p));
        }

        /// <summary>A skin point near an eye, moved (smoothly, by its direction on the grid) onto the
        /// lid sphere; points far from the eyes (and the back of the head, whose u and v repeat the
        /// front's) stay where they are.</summary>
        public static Vec3 OntoEyelids(SampleFaceMesh m, Vec3 point, Vec3 direction)
        {
            var p = m.Proportions;
            double lid = Radius(p) * (1 + LidClearance);
            for (int i = 0; i < 2; i++)
            {
                var c = m.EyeCenters[i];
                var slit = m.Eyes[i];
                double u = direction.X, v = direction.Y;
                double du = (u - slit.CenterU) / (1.75 * slit.HalfWidth), dv = (v - p.EyeHeight) / (0.9 * p.EyeRadius);
                double w = (1 - SampleFaceSurface.Smooth((Math.Sqrt(du * du + dv * dv) - 0.6) / 0.5)) * SampleFaceSurface.Smooth(direction.Z / 0.3);
                var offset = point - c;
                double d0 = offset.Length;
                if (d0 == 0) continue;
                double d1 = d0 + w * (lid - d0);
                // A smooth maximum with the lid sphere: no skin inside the eyeball, and no crease where it is reached.
                double k = 0.3 * Radius(p);
                double d2 = 0.5 * (d1 + lid + Math.Sqrt((d1 - lid) * (d1 - lid) + k * k));
                point = c + offset * (d2 / d0);
            }
            return point;
        }

        public static void AddEyeballs(SampleFaceMesh m)
        {
            for (int side = -1; side <= 1; side += 2) Add(m, side);
        }

        static void Add(SampleFaceMesh m, int side)
        {
            var p = m.Proportions;
            var center = m.EyeCenters[SampleFaceMesh.EyeIndex(side)];
            double radius = Radius(p);
            Vec3 Point(double theta, double phi)
            {
                // The pole (θ = 0) is the pupil; the cornea bulges over the front.
                var d = new Vec3(Math.Sin(theta) * Math.Sin(phi), Math.Sin(theta) * Math.Cos(phi), Math.Cos(theta));
                return center + radius * (1 + 0.10 * Math.Exp(-(theta * theta) / (0.45 * 0.45))) * d;
            }
            int first = m.Vertices.Count;
            m.EyeballFirst[SampleFaceMesh.EyeIndex(side)] = first;
            void Add(Vec3 position) => m.Vertices.Add(new SampleFaceVertex { Position = position, Part = SampleFacePart.Eyeball, Side = side });
            Add(Point(0, 0));
            for (int r = 1; r < p.EyeRings; r++)
                for (int k = 0; k < p.EyeSegments; k++)
                    Add(Point(Math.PI * r / p.EyeRings, 2 * Math.PI * k / p.EyeSegments));
            int last = m.Vertices.Count;
            Add(Point(Math.PI, 0));
            int uv = m.TexCoords.Count / 2;
            m.TexCoords.Add(0.5); m.TexCoords.Add(0.5);
            int V(int r, int k) => first + 1 + (r - 1) * p.EyeSegments + (k % p.EyeSegments);
            for (int k = 0; k < p.EyeSegments; k++)
            {
                m.Faces.Add(new[] { first, V(1, k + 1), V(1, k) });
                m.Faces.Add(new[] { last, V(p.EyeRings - 1, k), V(p.EyeRings - 1, k + 1) });
                m.FaceTexCoords.Add(new[] { uv, uv, uv });
                m.FaceTexCoords.Add(new[] { uv, uv, uv });
            }
            for (int r = 1; r < p.EyeRings - 1; r++)
                for (int k = 0; k < p.EyeSegments; k++)
                {
                    m.Faces.Add(new[] { V(r, k), V(r, k + 1), V(r + 1, k + 1), V(r + 1, k) });
                    m.FaceTexCoords.Add(new[] { uv, uv, uv, uv });
                }
        }
    }
}
