using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Output
{
    /// <summary>
    /// A contact sheet of expressions — the source's row above the target's, neutral first — so a
    /// batch can be checked at a glance without opening a 3D package. A small z-buffered software
    /// rasteriser: orthographic view from the front (the mesh's principal axes decide which way
    /// is front follows the OBJ habit of faces looking along +z with y up, in the source's frame;
    /// each row may give its own view, so a target in another frame is seen from its front too).
    /// Lambert shading. No dependency: the core must stay engine-free.
    /// </summary>
    public static class ContactSheet
    {
        public sealed class Row
        {
            public string Label;
            public int[] Triangles;
            public List<Vec3[]> Frames = new List<Vec3[]>();
            public (byte r, byte g, byte b) Colour = (200, 170, 150);
            /// <summary>Direction the camera looks along, and up, in this row's frame.</summary>
            public Vec3 Forward = new Vec3(0, 0, -1);
            public Vec3 Up = new Vec3(0, 1, 0);
        }

        /// <summary>Renders rows of frames into cells of <paramref name="cell"/> pixels; returns PNG bytes.</summary>
        public static byte[] Render(IReadOnlyList<Row> rows, int cell = 192)
        {
            int columns = 0;
            foreach (var r in rows) columns = Math.Max(columns, r.Frames.Count);
            int width = columns * cell, height = rows.Count * cell;
            var rgb = new byte[3 * width * height];
            for (int i = 0; i < rgb.Length; i++) rgb[i] = 36;
            for (int ri = 0; ri < rows.Count; ri++)
            {
                var row = rows[ri];
                if (row.Frames.Count == 0) continue;
                var forward = row.Forward.Normalized();
                var upAxis = row.Up;
                var right = Vec3.Cross(upAxis, forward).Normalized();
                upAxis = Vec3.Cross(forward, right).Normalized();
                // One scale per row (from the neutral), so motion shows as motion.
                Vec3 lo = new Vec3(double.MaxValue, double.MaxValue, 0), hi = -lo;
                foreach (var p in row.Frames[0])
                {
                    var q = new Vec3(Vec3.Dot(p, right), Vec3.Dot(p, upAxis), 0);
                    lo = Vec3.Min(lo, q);
                    hi = Vec3.Max(hi, q);
                }
                double scale = 0.9 * cell / Math.Max(hi.X - lo.X, hi.Y - lo.Y);
                var centre = 0.5 * (lo + hi);
                // Motion is tinted: red where a vertex moves most (the row's largest motion is full red).
                double largest = 0;
                var motion = new double[row.Frames.Count][];
                for (int c = 0; c < row.Frames.Count; c++)
                {
                    motion[c] = new double[row.Frames[c].Length];
                    for (int v = 0; v < motion[c].Length; v++)
                    {
                        motion[c][v] = (row.Frames[c][v] - row.Frames[0][v]).Length;
                        largest = Math.Max(largest, motion[c][v]);
                    }
                }
                for (int c = 0; c < row.Frames.Count; c++)
                {
                    if (largest > 0) for (int v = 0; v < motion[c].Length; v++) motion[c][v] /= largest;
                    Draw(rgb, width, c * cell, ri * cell, cell, row.Frames[c], row.Triangles, right, upAxis, forward, scale, centre, row.Colour, motion[c]);
                }
            }
            return PngWriter.Encode(width, height, rgb);
        }

        static void Draw(byte[] rgb, int width, int x0, int y0, int cell, Vec3[] p, int[] tri, Vec3 right, Vec3 up, Vec3 forward,
                         double scale, Vec3 centre, (byte r, byte g, byte b) colour, double[] motion)
        {
            var normals = MeshAdjacency.VertexNormals(p, tri);
            var depth = new double[cell * cell];
            for (int i = 0; i < depth.Length; i++) depth[i] = double.MaxValue;
            var light = (-forward + 0.6 * up + 0.4 * right).Normalized();
            var screen = new Vec3[p.Length];
            for (int i = 0; i < p.Length; i++)
                screen[i] = new Vec3(cell / 2.0 + scale * (Vec3.Dot(p[i], right) - centre.X),
                                     cell / 2.0 - scale * (Vec3.Dot(p[i], up) - centre.Y),
                                     Vec3.Dot(p[i], forward));
            for (int t = 0; t < tri.Length / 3; t++)
            {
                int ia = tri[3 * t], ib = tri[3 * t + 1], ic = tri[3 * t + 2];
                Vec3 a = screen[ia], b = screen[ib], c = screen[ic];
                int minX = Math.Max(0, (int)Math.Floor(Math.Min(a.X, Math.Min(b.X, c.X))));
                int maxX = Math.Min(cell - 1, (int)Math.Ceiling(Math.Max(a.X, Math.Max(b.X, c.X))));
                int minY = Math.Max(0, (int)Math.Floor(Math.Min(a.Y, Math.Min(b.Y, c.Y))));
                int maxY = Math.Min(cell - 1, (int)Math.Ceiling(Math.Max(a.Y, Math.Max(b.Y, c.Y))));
                double area = (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
                if (Math.Abs(area) < 1e-12) continue;
                for (int y = minY; y <= maxY; y++)
                    for (int x = minX; x <= maxX; x++)
                    {
                        double px = x + 0.5, py = y + 0.5;
                        double w0 = ((b.X - px) * (c.Y - py) - (b.Y - py) * (c.X - px)) / area;
                        double w1 = ((c.X - px) * (a.Y - py) - (c.Y - py) * (a.X - px)) / area;
                        double w2 = 1 - w0 - w1;
                        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                        double z = w0 * a.Z + w1 * b.Z + w2 * c.Z;
                        int k = y * cell + x;
                        if (z >= depth[k]) continue;
                        depth[k] = z;
                        // Gouraud: interpolated vertex normals, Lambert plus a little ambient.
                        var n = (w0 * normals[ia] + w1 * normals[ib] + w2 * normals[ic]).Normalized();
                        double shade = 0.2 + 0.8 * Math.Max(0, Math.Abs(Vec3.Dot(n, light)));
                        double heat = Math.Min(1, w0 * motion[ia] + w1 * motion[ib] + w2 * motion[ic]);
                        int o = 3 * ((y0 + y) * width + x0 + x);
                        rgb[o] = (byte)(shade * (colour.r + heat * (235 - colour.r)));
                        rgb[o + 1] = (byte)(shade * (colour.g + heat * (60 - colour.g)));
                        rgb[o + 2] = (byte)(shade * (colour.b + heat * (50 - colour.b)));
                    }
            }
        }
    }
}
