using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The inside of the mouth: the lips' inner edge (the loop round the mouth's slit) extruded
    /// back into the head as a pouch of a few rings closed at the back, so an open mouth shows a
    /// surface behind the lips, its upper half staying with the skull and its lower half moving
    /// with the jaw.
    /// </summary>
    public static class SampleFaceMouth
    {
        /// <summary>Each ring of the pouch: how far back (fractions of the head's radius), how much of
        /// the lips' width it keeps, and its half height.</summary>
        static readonly (double back, double width, double height)[] Rings =
        {
            (0.03, 0.97, 0.012), (0.09, 0.90, 0.045), (0.18, 0.75, 0.065), (0.27, 0.48, 0.045),
        };

        public static void Add(SampleFaceMesh m)
        {
            var p = m.Proportions;
            var slit = m.Mouth;
            // The loop: the upper lip's edge from right to left, then the lower lip's back.
            var loop = new List<int>();
            for (int c = slit.First; c <= slit.Last; c++) loop.Add(m.Skin(slit.Ring, c));
            for (int c = slit.Last; c >= slit.First; c--) loop.Add(m.Skin(slit.Ring + 1, c));
            var center = 0.5 * (m.Vertices[m.Skin(slit.Ring, 0)].Position + m.Vertices[m.Skin(slit.Ring + 1, 0)].Position);
            m.MouthInsideFirst = m.Vertices.Count;
            var previous = loop;
            int uv = m.TexCoords.Count / 2;
            m.TexCoords.Add(0.5); m.TexCoords.Add(0.5);
            for (int k = 0; k < Rings.Length; k++)
            {
                var ring = new List<int>();
                foreach (int lip in loop)
                {
                    var edge = m.Vertices[lip];
                    var offset = edge.Position - center;
                    double across = slit.Profile(edge.U);
                    double sign = edge.BelowMouth ? -1 : 1;
                    double y = Lerp(offset.Y * 0.5, sign * Rings[k].height * p.Size * (0.3 + 0.7 * across), Math.Min(1, k / 1.5));
                    var position = center + new Vec3(offset.X * Rings[k].width, y, offset.Z - Rings[k].back * p.Size);
                    ring.Add(m.Vertices.Count);
                    m.Vertices.Add(new SampleFaceVertex
                    {
                        Position = position, Part = SampleFacePart.MouthInside, U = edge.U, V = edge.V,
                        BelowMouth = edge.BelowMouth, Depth = (k + 1) / (Rings.Length + 1.0),
                    });
                }
                Quads(m, previous, ring, uv);
                previous = ring;
            }
            int back = m.Vertices.Count;
            m.Vertices.Add(new SampleFaceVertex
            {
                Position = center - new Vec3(0, 0, 0.31 * p.Size), Part = SampleFacePart.MouthInside,
                U = 0, V = p.MouthHeight, Depth = 1, BelowMouth = false,
            });
            for (int i = 0; i < previous.Count; i++)
            {
                // Reversed against the lips' edge as the skin's quads use it, so the pouch faces into the mouth.
                m.Faces.Add(new[] { previous[(i + 1) % previous.Count], previous[i], back });
                m.FaceTexCoords.Add(new[] { uv, uv, uv });
            }
        }

        static void Quads(SampleFaceMesh m, List<int> outer, List<int> inner, int uv)
        {
            for (int i = 0; i < outer.Count; i++)
            {
                int j = (i + 1) % outer.Count;
                m.Faces.Add(new[] { outer[j], outer[i], inner[i], inner[j] });
                m.FaceTexCoords.Add(new[] { uv, uv, uv, uv });
            }
        }

        static double Lerp(double a, double b, double t) => a + (b - a) * t;
    }
}
