using System;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Output;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Output
{
    /// <summary>The contact sheet: its grid, its labels, its views, and the PNG it is written as.</summary>
    public class ContactSheetTests
    {
        static readonly string[] RowLabels = { "template", "target" };

        /// <summary>Two rows (template above target) of the sample head: the neutral and
        /// <paramref name="shapes"/> expressions, the six sample ones over and over.</summary>
        static List<ContactSheet.Row> Rows(int shapes)
        {
            var mesh = Procedural.SourceNeutral();
            var sample = Procedural.SourceShapes();
            var rows = new List<ContactSheet.Row>();
            foreach (var label in RowLabels)
            {
                var row = new ContactSheet.Row { Label = label, Triangles = mesh.Triangles };
                row.Frames.Add(mesh.Positions);
                for (int i = 0; i < shapes; i++) row.Frames.Add(sample[i % sample.Count]);
                rows.Add(row);
            }
            return rows;
        }

        static (int width, int height) PngSize(byte[] png) =>
            ((png[16] << 24) | (png[17] << 16) | (png[18] << 8) | png[19], (png[20] << 24) | (png[21] << 16) | (png[22] << 8) | png[23]);

        /// <summary>The pixels of a tile or band, for comparing two of them.</summary>
        static byte[] Region(ContactSheet.Image image, int x0, int y0, int width, int height)
        {
            var r = new byte[3 * width * height];
            for (int y = 0; y < height; y++) Array.Copy(image.Rgb, 3 * ((y0 + y) * image.Width + x0), r, 3 * y * width, 3 * width);
            return r;
        }

        static int Differing(byte[] a, byte[] b, int tolerance = 24)
        {
            int n = 0;
            for (int i = 0; i < a.Length; i += 3)
                if (Math.Abs(a[i] - b[i]) + Math.Abs(a[i + 1] - b[i + 1]) + Math.Abs(a[i + 2] - b[i + 2]) > tolerance) n++;
            return n;
        }

        [Test]
        public void WritesAValidPngOfTheImage()
        {
            var rows = Rows(2);
            var names = new[] { "neutral", "happiness", "sadness" };
            var png = ContactSheet.Render(rows, names, tile: 64);
            var image = ContactSheet.Draw(rows, names, tile: 64);
            Assert.That(png.Take(8), Is.EqualTo(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 }));
            Assert.That(PngSize(png), Is.EqualTo((image.Width, image.Height)));
            // Every chunk's CRC (over type and data) must check out, or viewers refuse the file.
            var idat = new MemoryStream();
            for (int at = 8; at < png.Length;)
            {
                int length = (png[at] << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3];
                uint crc = 0xFFFFFFFF;
                for (int i = at + 4; i < at + 8 + length; i++)
                {
                    crc ^= png[i];
                    for (int k = 0; k < 8; k++) crc = (crc & 1) != 0 ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
                }
                crc ^= 0xFFFFFFFF;
                int end = at + 8 + length;
                uint stored = (uint)((png[end] << 24) | (png[end + 1] << 16) | (png[end + 2] << 8) | png[end + 3]);
                Assert.That(stored, Is.EqualTo(crc), "chunk at " + at);
                if (png[at + 4] == 'I' && png[at + 5] == 'D') idat.Write(png, at + 8, length);
                at = end + 4;
            }
            // The image data, inflated: each row a 0 (no filter) and the image's row; the zlib
            // trailer is the Adler-32 of it all.
            var z = idat.ToArray();
            Assert.That((z[0], z[1]), Is.EqualTo(((byte)0x78, (byte)0x9C)));
            var raw = new MemoryStream();
            using (var inflate = new DeflateStream(new MemoryStream(z, 2, z.Length - 6), CompressionMode.Decompress)) inflate.CopyTo(raw);
            var data = raw.ToArray();
            Assert.That(data.Length, Is.EqualTo(image.Height * (1 + 3 * image.Width)));
            for (int y = 0; y < image.Height; y++)
            {
                Assert.That(data[y * (1 + 3 * image.Width)], Is.EqualTo(0));
                Assert.That(data.Skip(y * (1 + 3 * image.Width) + 1).Take(3 * image.Width), Is.EqualTo(image.Rgb.Skip(3 * y * image.Width).Take(3 * image.Width)), "row " + y);
            }
            uint a = 1, b = 0;
            foreach (var d in data) { a = (a + d) % 65521; b = (b + a) % 65521; }
            int n = z.Length;
            Assert.That((uint)((z[n - 4] << 24) | (z[n - 3] << 16) | (z[n - 2] << 8) | z[n - 1]), Is.EqualTo((b << 16) | a));
        }

        [Test]
        public void FiftySevenShapesAndTheNeutralMakeAGridOfEightColumns()
        {
            var rows = Rows(57);
            var names = new[] { "neutral" }.Concat(Enumerable.Range(1, 57).Select(i => "shape" + i)).ToArray();
            var layout = ContactSheet.Plan(58, RowLabels, 1);
            Assert.That(layout.Columns, Is.EqualTo(8));
            Assert.That(layout.GridRows, Is.EqualTo((58 + 7) / 8));
            Assert.That(layout.Tile, Is.GreaterThanOrEqualTo(256));
            var png = ContactSheet.Render(rows, names);
            var (width, height) = PngSize(png);
            Assert.That((width, height), Is.EqualTo((layout.Width, layout.Height)));
            Assert.That(width, Is.InRange(8 * 256, 8 * 256 + 400), "8 tiles across, gutter and gaps");
            Assert.That(height, Is.InRange(8 * 2 * 256, 8 * 2 * 256 + 8 * 80), "8 grid rows of two tiles and a label");
            // The last grid row holds the last two cells; the rest of it is bare page.
            Assert.That(layout.Cell(57), Is.EqualTo((layout.Cell(1).x, layout.Cell(7 * 8).y)));
        }

        [Test]
        public void FewShapesMakeOneGridRowAndMoreWrapAtEight()
        {
            var seven = ContactSheet.Plan(7, RowLabels, 1);
            Assert.That((seven.Columns, seven.GridRows), Is.EqualTo((7, 1)));
            var nine = ContactSheet.Plan(9, RowLabels, 1);
            Assert.That((nine.Columns, nine.GridRows), Is.EqualTo((8, 2)));
            Assert.That(nine.Cell(8), Is.EqualTo((nine.Cell(0).x, nine.Cell(0).y + nine.CellHeight + nine.Pad)));
            var both = ContactSheet.Plan(9, RowLabels, 2);
            Assert.That(both.CellWidth, Is.EqualTo(2 * both.Tile), "the views side by side in a cell");
            Assert.That(both.CellHeight, Is.EqualTo(nine.CellHeight), "the template above the target, as with one view");
            Assert.That(both.TileAt(3, 1, 1), Is.EqualTo((both.Cell(3).x + both.Tile, both.Cell(3).y + both.LabelHeight + both.Tile)));
        }

        [Test]
        public void EachCellIsLabelledWithItsShapesName()
        {
            var rows = Rows(2);
            var image = ContactSheet.Draw(rows, new[] { "neutral", "jawOpen", "eyeBlink_L" });
            var layout = ContactSheet.Plan(3, RowLabels, 1);
            var background = image.Pixel(layout.Label(0).x + 1, layout.Label(0).y + 1);
            var bands = Enumerable.Range(0, 3).Select(i =>
            {
                var (x, y, w, h) = layout.Label(i);
                return Region(image, x, y, w, h);
            }).ToArray();
            for (int i = 0; i < 3; i++)
            {
                int inked = 0;
                for (int k = 0; k < bands[i].Length; k += 3)
                    if ((bands[i][k], bands[i][k + 1], bands[i][k + 2]) != background) inked++;
                Assert.That(inked, Is.GreaterThan(100), $"cell {i}'s label band has its name drawn in it");
            }
            Assert.That(bands[1], Is.Not.EqualTo(bands[2]), "two names, two labels");
            // The same name draws the same label, wherever its cell is.
            var again = ContactSheet.Draw(rows, new[] { "neutral", "eyeBlink_L", "jawOpen" });
            Assert.That(Region(again, layout.Label(1).x, layout.Label(1).y, layout.Label(1).width, layout.Label(1).height), Is.EqualTo(bands[2]));
            // The gutter names the rows.
            var (tx, ty) = layout.TileAt(0, 0, 0);
            var gutter = Region(image, 0, ty, tx - layout.Pad, layout.Tile);
            Assert.That(Differing(gutter, Enumerable.Repeat(gutter[0], gutter.Length).ToArray(), 0), Is.GreaterThan(100), "'template' beside the template's tiles");
        }

        [Test]
        public void LongNamesAreCutWithAnEllipsisAndOthersKept()
        {
            Assert.That(BitmapFont.Fit("jawOpen", 244, 2), Is.EqualTo("jawOpen"));
            var cut = BitmapFont.Fit("mouthRollUpperAndLowerTogether_Left", 244, 2);
            Assert.That(cut, Does.StartWith("mouthRollUpper").And.EndWith("\u2026"));
            Assert.That(BitmapFont.Width(cut, 2), Is.LessThanOrEqualTo(244));
            Assert.That(BitmapFont.Width(cut + "x", 2), Is.GreaterThan(244), "as much of the name as fits");
            Assert.That(BitmapFont.Fit("sourire_\u00e9t\u00e9", 244, 2), Is.EqualTo("sourire_?t?"), "what the font lacks is a '?'");

            var rows = Rows(1);
            var layout = ContactSheet.Plan(2, RowLabels, 1);
            var (x, y, w, h) = layout.Label(1);
            var image = ContactSheet.Draw(rows, new[] { "neutral", "mouthRollUpperAndLowerTogether_Left" });
            var background = image.Pixel(x, y);
            for (int yy = y; yy < y + h; yy++)
            {
                Assert.That(image.Pixel(x, yy), Is.EqualTo(background), "the label stays inside its cell");
                Assert.That(image.Pixel(x + w - 1, yy), Is.EqualTo(background), "the label stays inside its cell");
            }
        }

        [Test]
        public void TheThreeQuarterViewDiffersFromTheFrontView()
        {
            var rows = Rows(1);
            var views = new[] { ContactSheetView.Front, ContactSheetView.ThreeQuarter };
            var image = ContactSheet.Draw(rows, new[] { "neutral", "happiness" }, views, tile: 128);
            var layout = ContactSheet.Plan(2, RowLabels, 2, 128);
            var (fx, fy) = layout.TileAt(0, 0, 0);
            var (qx, qy) = layout.TileAt(0, 0, 1);
            var front = Region(image, fx, fy, layout.Tile, layout.Tile);
            var quarter = Region(image, qx, qy, layout.Tile, layout.Tile);
            Assert.That(Differing(front, quarter), Is.GreaterThan(layout.Tile * layout.Tile / 10));
            // Both views are drawn: neither tile is bare.
            var card = image.Pixel(fx, fy);
            Assert.That(Enumerable.Range(0, layout.Tile * layout.Tile).Count(i => (quarter[3 * i], quarter[3 * i + 1], quarter[3 * i + 2]) != card),
                        Is.GreaterThan(layout.Tile * layout.Tile / 4), "the head fills the three-quarter tile");
            // Asked for alone, the three-quarter view is what the two-view sheet draws second.
            var alone = ContactSheet.Draw(rows, new[] { "neutral", "happiness" }, new[] { ContactSheetView.ThreeQuarter }, tile: 128);
            var aloneLayout = ContactSheet.Plan(2, RowLabels, 1, 128);
            var (ax, ay) = aloneLayout.TileAt(0, 0, 0);
            Assert.That(Region(alone, ax, ay, 128, 128), Is.EqualTo(quarter));
        }

        [Test]
        public void TheFaceIsNotMirroredItsLeftIsOnTheViewersRight()
        {
            // Faces look along +z with y up: the face's left is +x, on the viewer's right.
            var mesh = Procedural.SourceNeutral();
            var moved = mesh.Positions.Select(p => p.X > 0.2 ? p + new Vec3(0, 0, 0.1) : p).ToArray();
            var row = new ContactSheet.Row { Label = "template", Triangles = mesh.Triangles };
            row.Frames.Add(mesh.Positions);
            row.Frames.Add(moved);
            var image = ContactSheet.Draw(new[] { row }, new[] { "neutral", "left" }, tile: 128);
            var layout = ContactSheet.Plan(2, new[] { "template" }, 1, 128);
            var (x0, y0) = layout.TileAt(1, 0, 0);
            int left = 0, right = 0;
            for (int y = y0; y < y0 + 128; y++)
                for (int x = x0; x < x0 + 128; x++)
                {
                    var (r, g, _) = image.Pixel(x, y);
                    if (r > g + 60) { if (x < x0 + 64) left++; else right++; }
                }
            Assert.That(right, Is.GreaterThan(50), "red where the face's left side moved");
            Assert.That(left, Is.EqualTo(0), "and none on the other side");
        }

        [Test]
        public void ARowInAnotherFrameIsSeenFromItsOwnFront()
        {
            // The same head turned and tilted, with the row's view frame turned alike, draws the same tiles.
            var mesh = Procedural.SourceNeutral();
            var shape = Procedural.SourceShapes()[0];
            var axis = new Vec3(0.3, 1, 0.2).Normalized();
            Vec3 Turn(Vec3 p)
            {
                double a = 1.1, c = Math.Cos(a), s = Math.Sin(a);
                return c * p + s * Vec3.Cross(axis, p) + (1 - c) * Vec3.Dot(axis, p) * axis;
            }
            var plain = new ContactSheet.Row { Label = "target", Triangles = mesh.Triangles };
            plain.Frames.Add(mesh.Positions);
            plain.Frames.Add(shape);
            var turned = new ContactSheet.Row
            {
                Label = "target", Triangles = mesh.Triangles,
                Forward = Turn(new Vec3(0, 0, -1)), Up = Turn(new Vec3(0, 1, 0)),
            };
            turned.Frames.Add(mesh.Positions.Select(Turn).ToArray());
            turned.Frames.Add(shape.Select(Turn).ToArray());
            var views = new[] { ContactSheetView.Front, ContactSheetView.ThreeQuarter };
            var a0 = ContactSheet.Draw(new[] { plain }, null, views, tile: 128);
            var a1 = ContactSheet.Draw(new[] { turned }, null, views, tile: 128);
            Assert.That(Differing(a0.Rgb, a1.Rgb), Is.LessThan(a0.Width * a0.Height / 200), "the same sheet, up to rounding at edges");
        }
    }
}
