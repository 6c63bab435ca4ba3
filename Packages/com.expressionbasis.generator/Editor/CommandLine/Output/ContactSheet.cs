using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Output
{
    /// <summary>A way the contact sheet looks at a head.</summary>
    public enum ContactSheetView
    {
        /// <summary>From the front: along the row's <see cref="ContactSheet.Row.Forward"/>.</summary>
        Front,
        /// <summary>The front view turned <see cref="ContactSheet.ThreeQuarterDegrees"/> about the
        /// row's up axis, the camera moved round to the face's right, so that the depth of brows,
        /// nose, lips and jaw shows.</summary>
        ThreeQuarter,
    }

    /// <summary>
    /// A contact sheet of expressions, so a batch can be checked at a glance without opening a 3D
    /// package. A grid of cells, one per expression (neutral first), at most
    /// <see cref="MaxColumns"/> to a grid row, wrapping:
    /// <code>
    /// front view left, three-quarter right; red: where each expression moves the face  (legend)
    ///          +-------------------------+ +-------------------------+
    ///          |         neutral         | |         jawOpen         |       (label: the name)
    /// template | [front]  [three-quarter]| | [front]  [three-quarter]| ...  (rows[0], e.g. template)
    /// target   | [front]  [three-quarter]| | [front]  [three-quarter]|      (rows[1], e.g. target)
    ///          +-------------------------+ +-------------------------+
    /// </code>
    /// Each cell has the expression's name above it (cut with '…' if too long), then one line of
    /// tiles per row (the template above the target), one tile per view side by side (front, then
    /// three-quarter when asked for). The row names stand in a gutter left of each grid row; a
    /// legend line above the grid says which view is which and what the red means.
    /// <para>A small z-buffered software rasteriser draws each tile straight into the image:
    /// orthographic, Gouraud-shaded (interpolated vertex normals, Lambert plus ambient, lit from
    /// the camera's upper right), tinted red where the expression moves the face (the row's
    /// largest motion over all its frames is full red, so motion compares across cells). Each row
    /// has its own view frame (a target in another frame is seen from its front too) and its own
    /// scale, from its neutral, so that heads fill their tiles and motion shows as motion. Only one
    /// tile's depth buffer and one frame's normals are held at a time besides the image.</para>
    /// No dependency: this assembly is engine-free.
    /// </summary>
    public static class ContactSheet
    {
        public const int MaxColumns = 8;
        /// <summary>Tile size in pixels, unless the caller asks for another.</summary>
        public const int DefaultTile = 256;
        public const double ThreeQuarterDegrees = 40;

        static readonly (byte r, byte g, byte b) Page = (28, 28, 31), Card = (47, 47, 52),
                                                 NameInk = (238, 238, 238), HeaderInk = (150, 150, 160);

        public sealed class Row
        {
            /// <summary>The row's name in the gutter ("template", "target").</summary>
            public string Label;
            public int[] Triangles;
            /// <summary>One frame per cell: the neutral first, then the expressions.</summary>
            public List<Vec3[]> Frames = new List<Vec3[]>();
            public (byte r, byte g, byte b) Colour = (200, 170, 150);
            /// <summary>Direction the camera looks along, and up, in this row's frame (the front
            /// view: the face looks along -Forward, towards the camera).</summary>
            public Vec3 Forward = new Vec3(0, 0, -1);
            public Vec3 Up = new Vec3(0, 1, 0);
        }

        /// <summary>An RGB image, 3 bytes a pixel, rows top to bottom.</summary>
        public sealed class Image
        {
            public int Width, Height;
            public byte[] Rgb;

            public (byte r, byte g, byte b) Pixel(int x, int y)
            {
                int o = 3 * (y * Width + x);
                return (Rgb[o], Rgb[o + 1], Rgb[o + 2]);
            }
        }

        /// <summary>Where everything goes: sizes in pixels, and the places of cells, labels and tiles.</summary>
        public sealed class Layout
        {
            public int Cells, RowCount, ViewCount, Tile;
            /// <summary>Each font pixel is a square of this many pixels.</summary>
            public int TextScale;
            /// <summary>Gap between cells, and the margin round the grid.</summary>
            public int Pad;
            public int Columns, GridRows;
            public int HeaderHeight, LabelHeight, GutterWidth, CellWidth, CellHeight;
            public int Width, Height;

            /// <summary>Top-left corner of cell <paramref name="i"/> (its label band's).</summary>
            public (int x, int y) Cell(int i) =>
                (Pad + GutterWidth + (i % Columns) * (CellWidth + Pad), Pad + HeaderHeight + Pad + (i / Columns) * (CellHeight + Pad));

            /// <summary>Cell <paramref name="i"/>'s label band: its name is drawn in there.</summary>
            public (int x, int y, int width, int height) Label(int i)
            {
                var (x, y) = Cell(i);
                return (x, y, CellWidth, LabelHeight);
            }

            /// <summary>Top-left corner of the tile of cell <paramref name="i"/>, row <paramref name="row"/>, view <paramref name="view"/>.</summary>
            public (int x, int y) TileAt(int i, int row, int view)
            {
                var (x, y) = Cell(i);
                return (x + view * Tile, y + LabelHeight + row * Tile);
            }
        }

        /// <summary>The layout of <paramref name="cells"/> cells of <paramref name="rowLabels"/>.Count
        /// rows and <paramref name="viewCount"/> views.</summary>
        public static Layout Plan(int cells, IReadOnlyList<string> rowLabels, int viewCount, int tile = DefaultTile)
        {
            if (tile < 16) throw new ArgumentOutOfRangeException(nameof(tile), "a tile is at least 16 pixels");
            if (viewCount < 1) throw new ArgumentOutOfRangeException(nameof(viewCount), "at least one view");
            // Text two pixels a font pixel at 256-pixel tiles (12 pixels a character: about twenty
            // characters to a one-view cell), growing with the tile.
            int scale = Math.Max(1, tile / 128);
            var l = new Layout
            {
                Cells = cells, RowCount = rowLabels.Count, ViewCount = viewCount, Tile = tile, TextScale = scale,
                Pad = 4 * scale,
                Columns = Math.Max(1, Math.Min(MaxColumns, cells)),
                LabelHeight = (BitmapFont.GlyphHeight + 3) * scale,
            };
            l.HeaderHeight = l.LabelHeight;
            l.GridRows = Math.Max(1, (cells + l.Columns - 1) / l.Columns);
            int gutterText = 0;
            foreach (var label in rowLabels) gutterText = Math.Max(gutterText, BitmapFont.Width(label ?? "", scale));
            l.GutterWidth = gutterText == 0 ? 0 : gutterText + l.Pad;
            l.CellWidth = viewCount * tile;
            l.CellHeight = l.LabelHeight + l.RowCount * tile;
            l.Width = l.Pad + l.GutterWidth + l.Columns * (l.CellWidth + l.Pad);
            l.Height = l.Pad + l.HeaderHeight + l.Pad + l.GridRows * (l.CellHeight + l.Pad);
            return l;
        }

        /// <summary>Renders the sheet; returns PNG bytes. <paramref name="names"/>[i] labels cell i
        /// (frame i of every row); <paramref name="views"/> defaults to the front view alone.</summary>
        public static byte[] Render(IReadOnlyList<Row> rows, IReadOnlyList<string> names,
                                    IReadOnlyList<ContactSheetView> views = null, int tile = DefaultTile)
        {
            var image = Draw(rows, names, views, tile);
            return PngWriter.Encode(image.Width, image.Height, image.Rgb);
        }

        /// <summary>Renders the sheet into an image (see <see cref="Render"/>).</summary>
        public static Image Draw(IReadOnlyList<Row> rows, IReadOnlyList<string> names,
                                 IReadOnlyList<ContactSheetView> views = null, int tile = DefaultTile)
        {
            views = views == null || views.Count == 0 ? new[] { ContactSheetView.Front } : views;
            int cells = 0;
            var rowLabels = new string[rows.Count];
            for (int r = 0; r < rows.Count; r++)
            {
                cells = Math.Max(cells, rows[r].Frames.Count);
                rowLabels[r] = rows[r].Label;
            }
            var l = Plan(cells, rowLabels, views.Count, tile);
            var image = new Image { Width = l.Width, Height = l.Height, Rgb = new byte[3L * l.Width * l.Height] };
            Fill(image, 0, 0, l.Width, l.Height, Page);

            // Text two font pixels below the top of its band: capitals centred, room below for descenders.
            int textHeight = BitmapFont.Height(l.TextScale), textTop = 2 * l.TextScale;
            // The header: one line saying which view is which and what red means.
            Text(image, l.Pad, l.Pad + textTop, BitmapFont.Fit(Legend(views), l.Width - 2 * l.Pad, l.TextScale), l.TextScale, HeaderInk);

            // The gutter: each row's name beside its tiles, on every grid row.
            for (int g = 0; g < l.GridRows; g++)
                for (int r = 0; r < rows.Count; r++)
                {
                    if (string.IsNullOrEmpty(rows[r].Label)) continue;
                    var (_, y) = l.TileAt(g * l.Columns, r, 0);
                    string text = BitmapFont.Fit(rows[r].Label, l.GutterWidth - l.Pad, l.TextScale);
                    Text(image, l.Pad, y + (l.Tile - textHeight) / 2, text, l.TextScale, rows[r].Colour);
                }

            var cameras = new Camera[rows.Count, views.Count];
            var largest = new double[rows.Count];
            for (int r = 0; r < rows.Count; r++)
            {
                var row = rows[r];
                if (row.Frames.Count == 0) continue;
                for (int v = 0; v < views.Count; v++) cameras[r, v] = Camera.Fit(row, views[v], l.Tile);
                for (int f = 1; f < row.Frames.Count; f++)
                    for (int k = 0; k < row.Frames[f].Length; k++)
                        largest[r] = Math.Max(largest[r], (row.Frames[f][k] - row.Frames[0][k]).Length);
            }

            var depth = new double[l.Tile * l.Tile];
            for (int i = 0; i < cells; i++)
            {
                var (cx, cy) = l.Cell(i);
                Fill(image, cx, cy, l.CellWidth, l.CellHeight, Card);
                string name = names != null && i < names.Count && names[i] != null ? names[i] : (i == 0 ? "neutral" : "#" + i);
                string label = BitmapFont.Fit(name, l.CellWidth - 2 * l.Pad, l.TextScale);
                Text(image, cx + (l.CellWidth - BitmapFont.Width(label, l.TextScale)) / 2, cy + textTop, label, l.TextScale, NameInk);
                for (int r = 0; r < rows.Count; r++)
                {
                    var row = rows[r];
                    if (i >= row.Frames.Count) continue;
                    var p = row.Frames[i];
                    var neutral = row.Frames[0];
                    var normals = MeshAdjacency.VertexNormals(p, row.Triangles);
                    var motion = new double[p.Length];
                    if (largest[r] > 0)
                        for (int k = 0; k < p.Length; k++) motion[k] = (p[k] - neutral[k]).Length / largest[r];
                    for (int v = 0; v < views.Count; v++)
                    {
                        var (tx, ty) = l.TileAt(i, r, v);
                        DrawTile(image, tx, ty, l.Tile, depth, p, normals, row.Triangles, cameras[r, v], row.Colour, motion);
                    }
                }
            }
            return image;
        }

        /// <summary>The header's line: which view is which, and what red means.</summary>
        public static string Legend(IReadOnlyList<ContactSheetView> views)
        {
            string which = views.Count == 1 ? ViewName(views[0]) + " view"
                         : views.Count == 2 ? $"{ViewName(views[0])} view left, {ViewName(views[1])} right"
                         : "views left to right: " + string.Join(", ", views.Select(ViewName));
            return which + "; red: where each expression moves the face";
        }

        public static string ViewName(ContactSheetView view) => view == ContactSheetView.ThreeQuarter ? "three-quarter" : "front";

        /// <summary>An orthographic camera for one row and view, framed on the row's neutral
        /// (internal: the marker preview draws its tiles with it).</summary>
        internal struct Camera
        {
            public Vec3 Right, Up, Forward;
            public double Scale, CentreX, CentreY;

            public static Camera Fit(Row row, ContactSheetView view, int tile)
            {
                var forward = row.Forward.Normalized();
                // Right = forward × up: with the camera looking along -z and y up, +x is on the right.
                var right = Vec3.Cross(forward, row.Up).Normalized();
                var up = Vec3.Cross(right, forward).Normalized();
                if (view == ContactSheetView.ThreeQuarter)
                {
                    // Turn about up: looking a little to the right, the camera stands to the
                    // viewer's left of the face, i.e. at the face's right.
                    double a = ThreeQuarterDegrees * Math.PI / 180;
                    forward = (Math.Cos(a) * forward + Math.Sin(a) * right).Normalized();
                    right = Vec3.Cross(forward, up).Normalized();
                }
                double loX = double.MaxValue, loY = double.MaxValue, hiX = double.MinValue, hiY = double.MinValue;
                foreach (var p in row.Frames[0])
                {
                    double x = Vec3.Dot(p, right), y = Vec3.Dot(p, up);
                    loX = Math.Min(loX, x); hiX = Math.Max(hiX, x);
                    loY = Math.Min(loY, y); hiY = Math.Max(hiY, y);
                }
                double extent = Math.Max(hiX - loX, hiY - loY);
                return new Camera
                {
                    Right = right, Up = up, Forward = forward,
                    Scale = extent > 0 ? 0.9 * tile / extent : 1,
                    CentreX = 0.5 * (loX + hiX), CentreY = 0.5 * (loY + hiY),
                };
            }
        }

        internal static void DrawTile(Image image, int x0, int y0, int tile, double[] depth, Vec3[] p, Vec3[] normals, int[] tri,
                             Camera cam, (byte r, byte g, byte b) colour, double[] motion)
        {
            for (int i = 0; i < depth.Length; i++) depth[i] = double.MaxValue;
            var light = (-cam.Forward + 0.6 * cam.Up + 0.4 * cam.Right).Normalized();
            var screen = new Vec3[p.Length];
            for (int i = 0; i < p.Length; i++)
                screen[i] = new Vec3(tile / 2.0 + cam.Scale * (Vec3.Dot(p[i], cam.Right) - cam.CentreX),
                                     tile / 2.0 - cam.Scale * (Vec3.Dot(p[i], cam.Up) - cam.CentreY),
                                     Vec3.Dot(p[i], cam.Forward));
            var rgb = image.Rgb;
            int width = image.Width;
            for (int t = 0; t < tri.Length / 3; t++)
            {
                int ia = tri[3 * t], ib = tri[3 * t + 1], ic = tri[3 * t + 2];
                Vec3 a = screen[ia], b = screen[ib], c = screen[ic];
                int minX = Math.Max(0, (int)Math.Floor(Math.Min(a.X, Math.Min(b.X, c.X))));
                int maxX = Math.Min(tile - 1, (int)Math.Ceiling(Math.Max(a.X, Math.Max(b.X, c.X))));
                int minY = Math.Max(0, (int)Math.Floor(Math.Min(a.Y, Math.Min(b.Y, c.Y))));
                int maxY = Math.Min(tile - 1, (int)Math.Ceiling(Math.Max(a.Y, Math.Max(b.Y, c.Y))));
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
                        int k = y * tile + x;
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

        internal static void Fill(Image image, int x0, int y0, int w, int h, (byte r, byte g, byte b) colour)
        {
            for (int y = y0; y < y0 + h; y++)
                for (int x = x0; x < x0 + w; x++)
                {
                    int o = 3 * (y * image.Width + x);
                    image.Rgb[o] = colour.r;
                    image.Rgb[o + 1] = colour.g;
                    image.Rgb[o + 2] = colour.b;
                }
        }

        static void Text(Image image, int x, int y, string text, int scale, (byte r, byte g, byte b) colour) =>
            BitmapFont.Draw(image.Rgb, image.Width, image.Height, x, y, text, scale, colour);
    }
}
