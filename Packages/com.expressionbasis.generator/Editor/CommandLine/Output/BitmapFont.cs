using System;
using System.Text;

namespace ExpressionBasis.Output
{
    /// <summary>
    /// A 5 × 9 pixel bitmap font (printable ASCII and '…'), drawn scaled into an RGB buffer, for the
    /// contact sheet's labels. It is built in because this assembly may depend on nothing that
    /// draws text: it is engine-free (no UnityEngine, so no Font or TextMesh), netstandard2.1 has
    /// no System.Drawing, and its only allowed dependencies (Math.NET, CSparse) draw nothing; nor
    /// may it read a font file from the machine, which would make the sheet differ from one
    /// machine to the next. The glyphs were drawn for this project; no font was copied.
    /// </summary>
    public static class BitmapFont
    {
        /// <summary>Glyph size in font pixels: rows 0–6 hold capitals and digits (baseline under
        /// row 6), rows 7–8 the descenders; each character advances <see cref="Advance"/>.</summary>
        public const int GlyphWidth = 5, GlyphHeight = 9, Advance = 6;
        public const char Ellipsis = '\u2026';

        // Six blocks of sixteen glyphs, in code order from ' ' (32) to '~' (126), then '…';
        // '#' is ink. Each block is nine rows, glyphs side by side one column apart.
        static readonly string[] Sheet =
        {
            // ' '   '!'   '"'   '#'   '$'   '%'   '&'   "'"   '('   ')'   '*'   '+'   ','   '-'   '.'   '/'
            "..... ..#.. .#.#. .#.#. ..#.. ##... .##.. ..#.. ...#. .#... ..... ..... ..... ..... ..... ....#",
            "..... ..#.. .#.#. .#.#. .#### ##..# #..#. ..#.. ..#.. ..#.. ..#.. ..#.. ..... ..... ..... ....#",
            "..... ..#.. .#.#. ##### #.#.. ...#. #.#.. ..#.. .#... ...#. #.#.# ..#.. ..... ..... ..... ...#.",
            "..... ..#.. ..... .#.#. .###. ..#.. .#... ..... .#... ...#. .###. ##### ..... .###. ..... ..#..",
            "..... ..#.. ..... ##### ..#.# .#... #.#.# ..... .#... ...#. #.#.# ..#.. ..... ..... ..... .#...",
            "..... ..... ..... .#.#. ####. #..## #..#. ..... ..#.. ..#.. ..#.. ..#.. .##.. ..... .##.. #....",
            "..... ..#.. ..... .#.#. ..#.. ...## .##.# ..... ...#. .#... ..... ..... .##.. ..... .##.. #....",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..#.. ..... ..... .....",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .#... ..... ..... .....",
            // '0'   '1'   '2'   '3'   '4'   '5'   '6'   '7'   '8'   '9'   ':'   ';'   '<'   '='   '>'   '?'
            ".###. ..#.. .###. ##### ...#. ##### ..##. ##### .###. .###. ..... ..... ...#. ..... .#... .###.",
            "#...# .##.. #...# ...#. ..##. #.... .#... ....# #...# #...# .##.. .##.. ..#.. ..... ..#.. #...#",
            "#..## ..#.. ....# ..#.. .#.#. ####. #.... ...#. #...# #...# .##.. .##.. .#... ##### ...#. ....#",
            "#.#.# ..#.. ...#. ...#. #..#. ....# ####. ..#.. .###. .#### ..... ..... #.... ..... ....# ...#.",
            "##..# ..#.. ..#.. ....# ##### ....# #...# .#... #...# ....# .##.. .##.. .#... ##### ...#. ..#..",
            "#...# ..#.. .#... #...# ...#. #...# #...# .#... #...# ...#. .##.. .##.. ..#.. ..... ..#.. .....",
            ".###. .###. ##### .###. ...#. .###. .###. .#... .###. .##.. ..... ..#.. ...#. ..... .#... ..#..",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .#... ..... ..... ..... .....",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
            // '@'   'A'   'B'   'C'   'D'   'E'   'F'   'G'   'H'   'I'   'J'   'K'   'L'   'M'   'N'   'O'
            ".###. .###. ####. .###. ###.. ##### ##### .###. #...# .###. ..### #...# #.... #...# #...# .###.",
            "#...# #...# #...# #...# #..#. #.... #.... #...# #...# ..#.. ...#. #..#. #.... ##.## #...# #...#",
            "#.### #...# #...# #.... #...# #.... #.... #.... #...# ..#.. ...#. #.#.. #.... #.#.# ##..# #...#",
            "#.#.# ##### ####. #.... #...# ####. ####. #.### ##### ..#.. ...#. ##... #.... #.#.# #.#.# #...#",
            "#.### #...# #...# #.... #...# #.... #.... #...# #...# ..#.. ...#. #.#.. #.... #...# #..## #...#",
            "#.... #...# #...# #...# #..#. #.... #.... #...# #...# ..#.. #..#. #..#. #.... #...# #...# #...#",
            ".###. #...# ####. .###. ###.. ##### #.... .#### #...# .###. .##.. #...# ##### #...# #...# .###.",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
            // 'P'   'Q'   'R'   'S'   'T'   'U'   'V'   'W'   'X'   'Y'   'Z'   '['   '\\'  ']'   '^'   '_'
            "####. .###. ####. .#### ##### #...# #...# #...# #...# #...# ##### .###. #.... .###. ..#.. .....",
            "#...# #...# #...# #.... ..#.. #...# #...# #...# #...# #...# ....# .#... #.... ...#. .#.#. .....",
            "#...# #...# #...# #.... ..#.. #...# #...# #...# .#.#. .#.#. ...#. .#... .#... ...#. #...# .....",
            "####. #...# ####. .###. ..#.. #...# #...# #.#.# ..#.. ..#.. ..#.. .#... ..#.. ...#. ..... .....",
            "#.... #.#.# #.#.. ....# ..#.. #...# #...# #.#.# .#.#. ..#.. .#... .#... ...#. ...#. ..... .....",
            "#.... #..#. #..#. ....# ..#.. #...# .#.#. #.#.# #...# ..#.. #.... .#... ....# ...#. ..... .....",
            "#.... .##.# #...# ####. ..#.. .###. ..#.. .#.#. #...# ..#.. ##### .###. ....# .###. ..... .....",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... #####",
            "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
            // '`'   'a'   'b'   'c'   'd'   'e'   'f'   'g'   'h'   'i'   'j'   'k'   'l'   'm'   'n'   'o'
            ".#... ..... #.... ..... ....# ..... ..##. ..... #.... ..#.. ...#. #.... .##.. ..... ..... .....",
            "..#.. ..... #.... ..... ....# ..... .#..# ..... #.... ..... ..... #.... ..#.. ..... ..... .....",
            "..... .###. #.##. .###. .##.# .###. .#... .#### #.##. .##.. ..##. #..#. ..#.. ##.#. #.##. .###.",
            "..... ....# ##..# #.... #..## #...# ###.. #...# ##..# ..#.. ...#. #.#.. ..#.. #.#.# ##..# #...#",
            "..... .#### #...# #.... #...# ##### .#... #...# #...# ..#.. ...#. ##... ..#.. #.#.# #...# #...#",
            "..... #...# #...# #...# #...# #.... .#... #...# #...# ..#.. ...#. #.#.. ..#.. #.#.# #...# #...#",
            "..... .#### ####. .###. .#### .###. .#... .#### #...# .###. ...#. #..#. .###. #.#.# #...# .###.",
            "..... ..... ..... ..... ..... ..... ..... ....# ..... ..... #..#. ..... ..... ..... ..... .....",
            "..... ..... ..... ..... ..... ..... ..... .###. ..... ..... .##.. ..... ..... ..... ..... .....",
            // 'p'   'q'   'r'   's'   't'   'u'   'v'   'w'   'x'   'y'   'z'   '{'   '|'   '}'   '~'   '…'
            "..... ..... ..... ..... .#... ..... ..... ..... ..... ..... ..... ...## ..#.. ##... ..... .....",
            "..... ..... ..... ..... .#... ..... ..... ..... ..... ..... ..... ..#.. ..#.. ..#.. ..... .....",
            "####. .#### #.##. .#### ###.. #...# #...# #...# #...# #...# ##### ..#.. ..#.. ..#.. .#... .....",
            "#...# #...# ##..# #.... .#... #...# #...# #...# .#.#. #...# ...#. .#... ..#.. ...#. #.#.# .....",
            "#...# #...# #.... .###. .#... #...# #...# #.#.# ..#.. #...# ..#.. ..#.. ..#.. ..#.. ...#. .....",
            "#...# #...# #.... ....# .#..# #..## .#.#. #.#.# .#.#. #...# .#... ..#.. ..#.. ..#.. ..... .....",
            "####. .#### #.... ####. ..##. .##.# ..#.. .#.#. #...# .#### ##### ...## ..#.. ##... ..... #.#.#",
            "#.... ....# ..... ..... ..... ..... ..... ..... ..... ....# ..... ..... ..#.. ..... ..... .....",
            "#.... ....# ..... ..... ..... ..... ..... ..... ..... .###. ..... ..... ..... ..... ..... .....",
        };

        static readonly bool[][] Glyphs = Parse();

        static bool[][] Parse()
        {
            var glyphs = new bool[96][];
            for (int g = 0; g < glyphs.Length; g++)
            {
                int block = g / 16, column = (g % 16) * Advance;
                var ink = new bool[GlyphWidth * GlyphHeight];
                for (int y = 0; y < GlyphHeight; y++)
                    for (int x = 0; x < GlyphWidth; x++)
                        ink[y * GlyphWidth + x] = Sheet[block * GlyphHeight + y][column + x] == '#';
                glyphs[g] = ink;
            }
            return glyphs;
        }

        /// <summary>The glyph drawn for a character: its own, or '?' for one the font lacks.</summary>
        static bool[] Glyph(char c)
        {
            if (c == Ellipsis) return Glyphs[95];
            if (c < ' ' || c > '~') c = '?';
            return Glyphs[c - ' '];
        }

        /// <summary>Width in pixels of <paramref name="text"/> at <paramref name="scale"/> (no
        /// trailing gap).</summary>
        public static int Width(string text, int scale) => text.Length == 0 ? 0 : (text.Length * Advance - 1) * scale;

        public static int Height(int scale) => GlyphHeight * scale;

        /// <summary><paramref name="text"/> as drawn within <paramref name="width"/> pixels: whole if
        /// it fits, otherwise cut and ended with '…'. Characters outside printable ASCII are drawn
        /// as '?' (each UTF-16 surrogate pair as one), as are control characters.</summary>
        public static string Fit(string text, int width, int scale)
        {
            var s = new StringBuilder(text?.Length ?? 0);
            if (text != null)
                for (int i = 0; i < text.Length; i++)
                {
                    char c = text[i];
                    if (char.IsHighSurrogate(c) && i + 1 < text.Length && char.IsLowSurrogate(text[i + 1])) i++;
                    s.Append(c == Ellipsis || (c >= ' ' && c <= '~') ? c : '?');
                }
            int fits = Math.Max(0, (width / scale + 1) / Advance);
            if (s.Length <= fits) return s.ToString();
            if (fits == 0) return "";
            return s.ToString(0, fits - 1) + Ellipsis;
        }

        /// <summary>Draws <paramref name="text"/> with its top-left corner at (x, y), each font pixel
        /// a square of <paramref name="scale"/> pixels; what falls outside the image is skipped.</summary>
        public static void Draw(byte[] rgb, int width, int height, int x, int y, string text, int scale, (byte r, byte g, byte b) colour)
        {
            for (int i = 0; i < text.Length; i++)
            {
                var ink = Glyph(text[i]);
                int gx = x + i * Advance * scale;
                for (int py = 0; py < GlyphHeight * scale; py++)
                {
                    int yy = y + py;
                    if (yy < 0 || yy >= height) continue;
                    for (int px = 0; px < GlyphWidth * scale; px++)
                    {
                        int xx = gx + px;
                        if (xx < 0 || xx >= width || !ink[(py / scale) * GlyphWidth + px / scale]) continue;
                        int o = 3 * (yy * width + xx);
                        rgb[o] = colour.r;
                        rgb[o + 1] = colour.g;
                        rgb[o + 2] = colour.b;
                    }
                }
            }
        }
    }
}
