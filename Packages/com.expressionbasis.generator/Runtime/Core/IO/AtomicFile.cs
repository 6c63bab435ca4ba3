using System;
using System.IO;

namespace ExpressionBasis.IO
{
    /// <summary>Outputs are written whole or not at all: to a temporary file beside the target,
    /// then renamed over it, so a crash or a cancel never leaves half a file. Text is UTF-8
    /// without a byte-order mark; bytes that a reader kept because they were not UTF-8
    /// (<see cref="RawUtf8"/>) are written back as they were.</summary>
    public static class AtomicFile
    {
        public static void WriteAllText(string path, string text) => Write(path, w => w.Write(text));

        /// <summary>Streams the content through a writer into the temporary file, then renames it.</summary>
        public static void Write(string path, Action<TextWriter> write) => Commit(path, temp =>
        {
            using (var stream = new FileStream(temp, FileMode.CreateNew, FileAccess.Write, FileShare.None, 1 << 16))
            using (var writer = new StreamWriter(stream, RawUtf8.Encoding, 1 << 16))
                write(writer);
        });

        public static void WriteBytes(string path, byte[] bytes) => Commit(path, temp => File.WriteAllBytes(temp, bytes));

        static void Commit(string path, Action<string> writeTemporary)
        {
            var full = Path.GetFullPath(path);
            var dir = Path.GetDirectoryName(full);
            if (!string.IsNullOrEmpty(dir)) Directory.CreateDirectory(dir);
            var temp = Path.Combine(dir ?? ".", "." + Path.GetFileName(full) + "." + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp");
            try
            {
                writeTemporary(temp);
                if (File.Exists(full)) File.Replace(temp, full, null);
                else File.Move(temp, full);
            }
            catch
            {
                try { if (File.Exists(temp)) File.Delete(temp); } catch (IOException) { }
                throw;
            }
        }

        /// <summary>True when two paths name the same file (after resolving them).</summary>
        public static bool SamePath(string a, string b)
        {
            var fa = Path.GetFullPath(a).TrimEnd(Path.DirectorySeparatorChar);
            var fb = Path.GetFullPath(b).TrimEnd(Path.DirectorySeparatorChar);
            var comparison = Path.DirectorySeparatorChar == '\\' ? StringComparison.OrdinalIgnoreCase : StringComparison.Ordinal;
            return string.Equals(fa, fb, comparison);
        }
    }
}
