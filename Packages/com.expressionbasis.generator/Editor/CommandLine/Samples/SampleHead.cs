using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The project's own sample, made by code: a head-like source (a shaped latitude–longitude
    /// sphere of quads with triangle fans at the poles, UVs with a seam, and two eyeballs as
    /// separate pieces) with the six basic expressions the paper names — happiness, sadness,
    /// anger, surprise, disgust, fear — and a target head of clearly different proportions on the
    /// same topology. About 3,300 vertices.
    /// </summary>
    public static class SampleHead
    {
        public static readonly string[] ExpressionNames = { "happiness", "sadness", "anger", "surprise", "disgust", "fear" };

        /// <summary>Proportions of a head; the target differs from the source in every one.</summary>
        public sealed class Proportions
        {
            public double Size = 10, Width = 0.80, Height = 1.0, Depth = 0.90;
            public double Nose = 0.16, NoseLength = 0.10, Brow = 0.05, Cheeks = 0.04, JawTaper = 0.35, Chin = 0.05;
            public double EyeSpacing = 0.34, EyeHeight = 0.17, EyeRadius = 0.11;
            /// <summary>Tessellation: latitude rings and longitude segments of the head, and of each eye.</summary>
            public int Rings = 48, Segments = 64, EyeRings = 10, EyeSegments = 16;

            public Proportions WithResolution(int rings, int segments, int eyeRings, int eyeSegments)
            {
                var p = (Proportions)MemberwiseClone();
                p.Rings = rings;
                p.Segments = segments;
                p.EyeRings = eyeRings;
                p.EyeSegments = eyeSegments;
                return p;
            }
        }

        public static Proportions SourceProportions => new Proportions();

        public static Proportions TargetProportions => new Proportions
        {
            Size = 11, Width = 0.95, Height = 0.88, Depth = 0.85,
            Nose = 0.24, NoseLength = 0.14, Brow = 0.08, Cheeks = 0.07, JawTaper = 0.12, Chin = 0.10,
            EyeSpacing = 0.36, EyeHeight = 0.15, EyeRadius = 0.10,
        };


        /// <summary>The neutral mesh of a head of the given proportions.</summary>
        public static ObjMesh Neutral(Proportions p, string name) => Build(p, null, name);

        /// <summary>The head in one of the six expressions (<see cref="ExpressionNames"/>).</summary>
        public static ObjMesh Expression(Proportions p, string expression, string name) => Build(p, expression, name);

        static ObjMesh Build(Proportions p, string expression, string name)
        {
            var positions = new List<Vec3>();
            var faces = new List<int[]>();
            var uvs = new List<double>();
            var faceUvs = new List<int[]>();
            AddHead(p, expression, positions, faces, uvs, faceUvs);
            for (int side = -1; side <= 1; side += 2) AddEye(p, expression, side, positions, faces, uvs, faceUvs);
            return ObjMesh.FromFaces(name, positions, faces, uvs, faceUvs);
        }

        static void AddHead(Proportions p, string expression, List<Vec3> pos, List<int[]> faces, List<double> uvs, List<int[]> faceUvs)
        {
            int top = pos.Count;
            pos.Add(HeadPoint(p, expression, 0, 0));
            for (int r = 1; r < p.Rings; r++)
                for (int s = 0; s < p.Segments; s++)
                    pos.Add(HeadPoint(p, expression, Math.PI * r / p.Rings, 2 * Math.PI * s / p.Segments));
            int bottom = pos.Count;
            pos.Add(HeadPoint(p, expression, Math.PI, 0));
            int uv0 = uvs.Count / 2;
            // UVs: (p.Segments + 1) × (p.Rings + 1) grid, so the seam at φ = 2π has its own UVs while the
            // positions are shared (UV seams must not split vertices).
            for (int r = 0; r <= p.Rings; r++)
                for (int s = 0; s <= p.Segments; s++) { uvs.Add(s / (double)p.Segments); uvs.Add(1 - r / (double)p.Rings); }
            int V(int r, int s) => top + 1 + (r - 1) * p.Segments + (s % p.Segments);
            int T(int r, int s) => uv0 + r * (p.Segments + 1) + s;
            for (int s = 0; s < p.Segments; s++)
            {
                faces.Add(new[] { top, V(1, s), V(1, s + 1) });
                faceUvs.Add(new[] { T(0, s), T(1, s), T(1, s + 1) });
                faces.Add(new[] { bottom, V(p.Rings - 1, s + 1), V(p.Rings - 1, s) });
                faceUvs.Add(new[] { T(p.Rings, s), T(p.Rings - 1, s + 1), T(p.Rings - 1, s) });
            }
            for (int r = 1; r < p.Rings - 1; r++)
                for (int s = 0; s < p.Segments; s++)
                {
                    faces.Add(new[] { V(r, s), V(r + 1, s), V(r + 1, s + 1), V(r, s + 1) });
                    faceUvs.Add(new[] { T(r, s), T(r + 1, s), T(r + 1, s + 1), T(r, s + 1) });
                }
        }

        /// <summary>A point of the head at polar angle θ (0 at the crown) and azimuth φ (0 at the face).</summary>
        static Vec3 HeadPoint(Proportions p, string expression, double theta, double phi)
        {
            var d = new Vec3(Math.Sin(theta) * Math.Sin(phi), Math.Cos(theta), Math.Sin(theta) * Math.Cos(phi));
            double u = d.X, v = d.Y, front = Math.Max(0, d.Z);
            double r = 1
                + p.Nose * front * G(u, v + 0.05, 0.09, 0.16 + p.NoseLength)
                + p.Brow * front * G(0, v - 0.30, 1.0, 0.07)
                + p.Cheeks * front * (G(u - 0.4, v + 0.1, 0.15, 0.15) + G(u + 0.4, v + 0.1, 0.15, 0.15))
                + p.Chin * front * G(u, v + 0.75, 0.2, 0.12);
            double taper = v < -0.2 ? 1 - p.JawTaper * (-v - 0.2) : 1;
            var point = p.Size * r * new Vec3(p.Width * taper * d.X, p.Height * d.Y, p.Depth * d.Z);
            if (expression == null) return point;
            return point + p.Size * front * Displacement(expression, u, v);
        }

        /// <summary>Each expression as a displacement field over face coordinates (u, v) ∈ [−1, 1]².</summary>
        static Vec3 Displacement(string e, double u, double v)
        {
            // Features: mouth corners, mouth, jaw, inner/outer brows, nose wings, cheeks.
            double cornerL = G(u - 0.30, v + 0.45, 0.12, 0.10), cornerR = G(u + 0.30, v + 0.45, 0.12, 0.10);
            double corners = cornerL + cornerR;
            double sideX = cornerL - cornerR; // +1 on the left corner, −1 on the right
            double upperLip = G(u, v + 0.36, 0.22, 0.06), lowerLip = G(u, v + 0.52, 0.22, 0.07);
            double jaw = Smooth(-(v + 0.45) / 0.25) * G(u, 0, 0.6, 10);
            double innerBrow = G(u - 0.12, v - 0.30, 0.1, 0.08) + G(u + 0.12, v - 0.30, 0.1, 0.08);
            double outerBrow = G(u - 0.35, v - 0.30, 0.12, 0.08) + G(u + 0.35, v - 0.30, 0.12, 0.08);
            double innerSide = G(u - 0.12, v - 0.30, 0.1, 0.08) - G(u + 0.12, v - 0.30, 0.1, 0.08);
            double noseWings = G(u - 0.10, v + 0.15, 0.07, 0.07) + G(u + 0.10, v + 0.15, 0.07, 0.07);
            double cheeks = G(u - 0.38, v + 0.12, 0.14, 0.12) + G(u + 0.38, v + 0.12, 0.14, 0.12);
            switch (e)
            {
                case "happiness":
                    return new Vec3(0.04 * sideX, 0.06 * corners + 0.02 * cheeks, 0.01 * corners + 0.015 * cheeks);
                case "sadness":
                    return new Vec3(-0.01 * sideX, -0.05 * corners + 0.035 * innerBrow - 0.01 * lowerLip, 0.01 * lowerLip);
                case "anger":
                    return new Vec3(-0.03 * innerSide, -0.04 * innerBrow - 0.015 * outerBrow + 0.01 * (upperLip - lowerLip), -0.01 * (upperLip + lowerLip));
                case "surprise":
                    return new Vec3(0, 0.05 * (innerBrow + outerBrow) - 0.12 * jaw, -0.02 * jaw);
                case "disgust":
                    return new Vec3(0, 0.03 * noseWings + 0.04 * upperLip - 0.02 * innerBrow + 0.015 * cheeks, 0.01 * noseWings);
                case "fear":
                    return new Vec3(0.05 * sideX - 0.015 * innerSide, 0.045 * innerBrow + 0.02 * outerBrow - 0.05 * jaw - 0.01 * corners, -0.01 * jaw);
                default:
                    throw new ArgumentException("unknown sample expression " + e);
            }
        }

        static void AddEye(Proportions p, string expression, int side, List<Vec3> pos, List<int[]> faces, List<double> uvs, List<int[]> faceUvs)
        {
            double radius = p.EyeRadius * p.Size;
            var center = p.Size * new Vec3(side * p.EyeSpacing * p.Width, p.EyeHeight * p.Height, 0.82 * p.Depth);
            // Surprise and fear roll the eyes up (a rotation about x): pieces that move need an anchor.
            double look = expression == "surprise" ? 0.25 : expression == "fear" ? 0.15 : 0;
            double c = Math.Cos(look), s = Math.Sin(look);
            Vec3 Point(double theta, double phi)
            {
                // The eye looks along +z; its pole is the pupil.
                var d = new Vec3(Math.Sin(theta) * Math.Sin(phi), Math.Sin(theta) * Math.Cos(phi), Math.Cos(theta));
                var rotated = new Vec3(d.X, c * d.Y + s * d.Z, -s * d.Y + c * d.Z);
                return center + radius * rotated;
            }
            int first = pos.Count;
            pos.Add(Point(0, 0));
            for (int r = 1; r < p.EyeRings; r++)
                for (int k = 0; k < p.EyeSegments; k++)
                    pos.Add(Point(Math.PI * r / p.EyeRings, 2 * Math.PI * k / p.EyeSegments));
            int last = pos.Count;
            pos.Add(Point(Math.PI, 0));
            int uv = uvs.Count / 2;
            uvs.Add(0.5); uvs.Add(0.5);
            int V(int r, int k) => first + 1 + (r - 1) * p.EyeSegments + (k % p.EyeSegments);
            for (int k = 0; k < p.EyeSegments; k++)
            {
                faces.Add(new[] { first, V(1, k + 1), V(1, k) });
                faces.Add(new[] { last, V(p.EyeRings - 1, k), V(p.EyeRings - 1, k + 1) });
                faceUvs.Add(new[] { uv, uv, uv });
                faceUvs.Add(new[] { uv, uv, uv });
            }
            for (int r = 1; r < p.EyeRings - 1; r++)
                for (int k = 0; k < p.EyeSegments; k++)
                {
                    faces.Add(new[] { V(r, k), V(r, k + 1), V(r + 1, k + 1), V(r + 1, k) });
                    faceUvs.Add(new[] { uv, uv, uv, uv });
                }
        }

        /// <summary>An anisotropic Gaussian bump.</summary>
        static double G(double x, double y, double sx, double sy) => Math.Exp(-(x * x) / (sx * sx) - (y * y) / (sy * sy));

        static double Smooth(double t)
        {
            t = Math.Max(0, Math.Min(1, t));
            return t * t * (3 - 2 * t);
        }
    }
}
