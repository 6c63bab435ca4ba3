using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace ExpressionBasis.Pipeline
{
    /// <summary>Expands --source-shapes arguments: a file, a folder (every .obj in it) or a glob
    /// (* and ? within a name, ** across folders).</summary>
    public static class ShapePaths
    {
        public static List<string> Expand(IEnumerable<string> patterns)
        {
            var result = new List<string>();
            var seen = new HashSet<string>(StringComparer.Ordinal);
            foreach (var pattern in patterns)
            {
                var found = ExpandOne(pattern);
                if (found.Count == 0)
                    throw new UsageException($"--source-shapes '{pattern}' matches no .obj file");
                foreach (var f in found)
                    if (seen.Add(Path.GetFullPath(f))) result.Add(f);
            }
            return result;
        }

        static List<string> ExpandOne(string pattern)
        {
            var list = new List<string>();
            if (File.Exists(pattern)) { list.Add(pattern); return list; }
            if (Directory.Exists(pattern))
            {
                foreach (var f in Directory.GetFiles(pattern))
                    if (f.EndsWith(".obj", StringComparison.OrdinalIgnoreCase)) list.Add(f);
                list.Sort(StringComparer.Ordinal);
                return list;
            }
            if (pattern.IndexOfAny(new[] { '*', '?' }) < 0)
                throw new UsageException($"--source-shapes '{pattern}': no such file or folder");
            // The folder part before the first wildcard is searched; the rest is matched as a regex.
            var normalized = pattern.Replace('\\', '/');
            int wild = normalized.IndexOfAny(new[] { '*', '?' });
            int slash = normalized.LastIndexOf('/', wild);
            string root = slash < 0 ? "." : normalized.Substring(0, slash);
            if (root.Length == 0) root = "/";
            string rest = slash < 0 ? normalized : normalized.Substring(slash + 1);
            if (!Directory.Exists(root)) return list;
            var regex = new Regex("^" + GlobToRegex(rest) + "$");
            bool recursive = rest.Contains("/") || rest.Contains("**");
            foreach (var f in Directory.GetFiles(root, "*", recursive ? SearchOption.AllDirectories : SearchOption.TopDirectoryOnly))
            {
                var relative = f.Substring(root.Length).Replace('\\', '/').TrimStart('/');
                if (regex.IsMatch(relative) && f.EndsWith(".obj", StringComparison.OrdinalIgnoreCase)) list.Add(f);
            }
            list.Sort(StringComparer.Ordinal);
            return list;
        }

        static string GlobToRegex(string glob)
        {
            var sb = new System.Text.StringBuilder();
            for (int i = 0; i < glob.Length; i++)
            {
                char c = glob[i];
                if (c == '*' && i + 1 < glob.Length && glob[i + 1] == '*')
                {
                    i++;
                    if (i + 1 < glob.Length && glob[i + 1] == '/') { i++; sb.Append("(?:.*/)?"); }
                    else sb.Append(".*");
                }
                else if (c == '*') sb.Append("[^/]*");
                else if (c == '?') sb.Append("[^/]");
                else sb.Append(Regex.Escape(c.ToString()));
            }
            return sb.ToString();
        }

        /// <summary>The shape name: the file's stem.</summary>
        public static string ShapeName(string path) => Path.GetFileNameWithoutExtension(path);
    }
}
