using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;
using ExpressionBasis.Landmarks;

namespace ExpressionBasis.Output
{
    /// <summary>
    /// The suggested markers drawn for checking: the template (left) and the target (right), front
    /// view above and side view below, each landmark a numbered dot coloured by confidence (red
    /// low, yellow, green high; the template's dots white), and a legend of numbers and names. The
    /// target is seen from where the found pose puts the template's camera, so both face the same way.
    /// </summary>
    public static class MarkerPreview
    {
        public const int Tile = 480;
        const int Pad = 8, TextScale = 2, LegendWidth = 300, HeaderHeight = 28;

        public static byte[] Render(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles, SuggestionResult suggestion)
        {
            var rotation = suggestion.Pose.Transform.Rotation;
            // The template's own frame: Y up, facing +z (the ICT's and most templates'); the side view from its right (−x).
            var views = new[] { (label: "front", forward: new Vec3(0, 0, -1)), (label: "side", forward: new Vec3(1, 0, 0)) };
            var up = new Vec3(0, 1, 0);
            int width = 2 * Tile + 3 * Pad + LegendWidth, rows = views.Length;
            int legendLines = suggestion.Markers.Count;
            int lineHeight = BitmapFont.Height(TextScale) / 2 + 4;
            int height = Math.Max(HeaderHeight + rows * (Tile + Pad) + Pad, HeaderHeight + Pad + legendLines * lineHeight + Pad);
            var image = new ContactSheet.Image { Width = width, Height = height, Rgb = new byte[3L * width * height] };
            ContactSheet.Fill(image, 0, 0, width, height, (28, 28, 31));
            BitmapFont.Draw(image.Rgb, width, height, Pad, Pad, "template (left), target (right); dots: red low, green high confidence", TextScale, (220, 220, 225));
            var depth = new double[Tile * Tile];
            for (int v = 0; v < views.Length; v++)
            {
                int y0 = HeaderHeight + v * (Tile + Pad);
                DrawMesh(image, Pad, y0, depth, source, sourceTriangles, views[v].forward, up, (150, 160, 175), suggestion, true);
                DrawMesh(image, 2 * Pad + Tile, y0, depth, target, targetTriangles, rotation * views[v].forward, rotation * up, (200, 170, 150), suggestion, false);
                BitmapFont.Draw(image.Rgb, width, height, Pad + 4, y0 + 4, views[v].label, TextScale / 2 + 1, (235, 235, 240));
            }
            int lx = 3 * Pad + 2 * Tile;
            for (int i = 0; i < suggestion.Markers.Count; i++)
            {
                var m = suggestion.Markers[i];
                string line = BitmapFont.Fit($"{i + 1} {m.Name} {m.Confidence:0.00}", LegendWidth - Pad, 1);
                BitmapFont.Draw(image.Rgb, width, height, lx, HeaderHeight + i * lineHeight, line, 1, Colour(m.Confidence));
            }
            return PngWriter.Encode(image.Width, image.Height, image.Rgb);
        }

        static void DrawMesh(ContactSheet.Image image, int x0, int y0, double[] depth, Vec3[] p, int[] tri, Vec3 forward, Vec3 up,
                             (byte r, byte g, byte b) colour, SuggestionResult suggestion, bool template)
        {
            var row = new ContactSheet.Row { Triangles = tri, Forward = forward, Up = up };
            row.Frames.Add(p);
            var camera = ContactSheet.Camera.Fit(row, ContactSheetView.Front, Tile);
            ContactSheet.DrawTile(image, x0, y0, Tile, depth, p, MeshAdjacency.VertexNormals(p, tri), tri, camera, colour, new double[p.Length]);
            double tolerance = 3 / camera.Scale;
            for (int i = 0; i < suggestion.Markers.Count; i++)
            {
                var m = suggestion.Markers[i];
                var q = p[template ? m.Source : m.Target];
                int x = (int)(Tile / 2.0 + camera.Scale * (Vec3.Dot(q, camera.Right) - camera.CentreX));
                int y = (int)(Tile / 2.0 - camera.Scale * (Vec3.Dot(q, camera.Up) - camera.CentreY));
                if (x < 2 || y < 2 || x >= Tile - 2 || y >= Tile - 2) continue;
                if (Vec3.Dot(q, camera.Forward) > depth[y * Tile + x] + tolerance) continue; // hidden behind the surface
                var c = template ? ((byte)255, (byte)255, (byte)255) : Colour(m.Confidence);
                Dot(image, x0 + x, y0 + y, c);
                BitmapFont.Draw(image.Rgb, image.Width, image.Height, x0 + x + 3, y0 + y - 4, (i + 1).ToString(System.Globalization.CultureInfo.InvariantCulture), 1, c);
            }
        }

        static void Dot(ContactSheet.Image image, int cx, int cy, (byte r, byte g, byte b) c)
        {
            for (int y = cy - 2; y <= cy + 2; y++)
                for (int x = cx - 2; x <= cx + 2; x++)
                {
                    if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > 5 || x < 0 || y < 0 || x >= image.Width || y >= image.Height) continue;
                    int o = 3 * (y * image.Width + x);
                    image.Rgb[o] = c.r;
                    image.Rgb[o + 1] = c.g;
                    image.Rgb[o + 2] = c.b;
                }
        }

        /// <summary>Red (0) through yellow (0.5) to green (1).</summary>
        public static (byte r, byte g, byte b) Colour(double confidence)
        {
            double t = Math.Max(0, Math.Min(1, confidence));
            return t < 0.5 ? ((byte)240, (byte)(60 + 360 * t), (byte)50) : ((byte)(240 - 400 * (t - 0.5)), (byte)240, (byte)60);
        }
    }
}
