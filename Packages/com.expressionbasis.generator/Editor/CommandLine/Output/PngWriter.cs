using System.IO;
using System.IO.Compression;

namespace ExpressionBasis.Output
{
    /// <summary>Writes 8-bit RGB PNG files: signature, IHDR, one zlib IDAT (deflate from the base
    /// library, wrapped by hand since netstandard2.1 has no ZLibStream), IEND.</summary>
    public static class PngWriter
    {
        public static byte[] Encode(int width, int height, byte[] rgb)
        {
            // The rows go through deflate one by one (each after its filter byte), the zlib
            // checksum taken as they go, so that no second copy of a large image is made.
            var z = new MemoryStream();
            z.WriteByte(0x78);
            z.WriteByte(0x9C);
            uint a = 1, b = 0;
            var filter = new byte[] { 0 }; // filter: none
            using (var deflate = new DeflateStream(z, CompressionLevel.Optimal, leaveOpen: true))
            {
                for (int y = 0; y < height; y++)
                {
                    deflate.Write(filter, 0, 1);
                    deflate.Write(rgb, 3 * width * y, 3 * width);
                    Adler32(filter, 0, 1, ref a, ref b);
                    Adler32(rgb, 3 * width * y, 3 * width, ref a, ref b);
                }
            }
            WriteBigEndian(z, (b << 16) | a);
            var png = new MemoryStream();
            png.Write(new byte[] { 137, 80, 78, 71, 13, 10, 26, 10 }, 0, 8);
            var header = new MemoryStream();
            WriteBigEndian(header, (uint)width);
            WriteBigEndian(header, (uint)height);
            header.Write(new byte[] { 8, 2, 0, 0, 0 }, 0, 5); // 8 bits, RGB, deflate, no filter set, no interlace
            Chunk(png, "IHDR", header.ToArray());
            Chunk(png, "IDAT", z.ToArray());
            Chunk(png, "IEND", new byte[0]);
            return png.ToArray();
        }

        static void Chunk(Stream s, string type, byte[] data)
        {
            WriteBigEndian(s, (uint)data.Length);
            var typeBytes = System.Text.Encoding.ASCII.GetBytes(type);
            s.Write(typeBytes, 0, 4);
            s.Write(data, 0, data.Length);
            uint crc = Crc(typeBytes, 0xFFFFFFFFu);
            crc = Crc(data, crc) ^ 0xFFFFFFFFu;
            WriteBigEndian(s, crc);
        }

        static uint[] _table;

        static uint Crc(byte[] data, uint crc)
        {
            if (_table == null)
            {
                var t = new uint[256];
                for (uint n = 0; n < 256; n++)
                {
                    uint c = n;
                    for (int k = 0; k < 8; k++) c = (c & 1) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
                    t[n] = c;
                }
                _table = t;
            }
            foreach (var b in data) crc = _table[(crc ^ b) & 0xFF] ^ (crc >> 8);
            return crc;
        }

        static void Adler32(byte[] data, int offset, int count, ref uint a, ref uint b)
        {
            for (int i = offset; i < offset + count; i++)
            {
                a = (a + data[i]) % 65521;
                b = (b + a) % 65521;
            }
        }

        static void WriteBigEndian(Stream s, uint v)
        {
            s.WriteByte((byte)(v >> 24));
            s.WriteByte((byte)(v >> 16));
            s.WriteByte((byte)(v >> 8));
            s.WriteByte((byte)v);
        }
    }
}
