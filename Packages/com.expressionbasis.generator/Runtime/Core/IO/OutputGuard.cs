using System;
using System.Collections.Generic;
using System.IO;

namespace ExpressionBasis.IO
{
    /// <summary>
    /// Refuses, before any work, outputs that would overwrite an input or cannot be written: the
    /// same path spelled differently, the same file reached through a linked folder, a folder where
    /// a file is to be written, a file where the output folder should be.
    /// </summary>
    public static class OutputGuard
    {
        /// <summary>Throws <paramref name="refuse"/>(message) for the first problem found.</summary>
        public static void Check(string outputFolder, IEnumerable<string> outputFiles, IEnumerable<string> inputFiles, Func<string, Exception> refuse)
        {
            if (outputFolder != null && File.Exists(outputFolder))
                throw refuse($"--out {outputFolder} is a file; it must be a folder (created if missing)");
            var inputs = new List<string>(inputFiles);
            var outputs = new List<string>(outputFiles);
            // Each input's full path once (AtomicFile.SamePath's spelling), the first input of each
            // kept, rather than both paths of every output-input pair (57 × 59 on the ICT head).
            var comparer = Path.DirectorySeparatorChar == '\\' ? StringComparer.OrdinalIgnoreCase : StringComparer.Ordinal;
            var inputByPath = new Dictionary<string, string>(comparer);
            foreach (var input in inputs)
            {
                var full = Path.GetFullPath(input).TrimEnd(Path.DirectorySeparatorChar);
                if (!inputByPath.ContainsKey(full)) inputByPath.Add(full, input);
            }
            foreach (var output in outputs)
            {
                if (Directory.Exists(output)) throw refuse($"output {output} is a folder; a file is to be written there");
                if (inputByPath.TryGetValue(Path.GetFullPath(output).TrimEnd(Path.DirectorySeparatorChar), out var input))
                    throw refuse($"output {output} would overwrite the input {input}; choose another output");
            }
            foreach (var output in outputs) CheckFolderCanBeMade(output, refuse);
            // A folder reached through a link has another spelling: probe for it. A file created
            // in the output's folder that appears in an input's folder means they are one folder.
            var probed = new HashSet<string>(StringComparer.Ordinal);
            foreach (var output in outputs)
            {
                var folder = Path.GetDirectoryName(Path.GetFullPath(output));
                if (folder == null || !Directory.Exists(folder) || !probed.Add(folder)) continue;
                var name = ".expression-basis-probe-" + Guid.NewGuid().ToString("N");
                var probe = Path.Combine(folder, name);
                try
                {
                    try { using (File.Create(probe)) { } }
                    catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
                    {
                        throw refuse($"cannot write in {folder}: {e.Message}");
                    }
                    foreach (var input in inputs)
                    {
                        var inputFolder = Path.GetDirectoryName(Path.GetFullPath(input));
                        if (inputFolder == null || !File.Exists(Path.Combine(inputFolder, name))) continue;
                        foreach (var o in outputs)
                            if (string.Equals(Path.GetDirectoryName(Path.GetFullPath(o)), folder, StringComparison.Ordinal) &&
                                string.Equals(Path.GetFileName(o), Path.GetFileName(input), StringComparison.Ordinal))
                                throw refuse($"output {o} would overwrite the input {input} (the same folder through a link); choose another output");
                    }
                }
                finally
                {
                    try { File.Delete(probe); } catch (IOException) { } catch (UnauthorizedAccessException) { }
                }
            }
        }

        /// <summary>Refuses two outputs that are one file (the same path spelled differently).
        /// Each output is (the option or output that names it, its path).</summary>
        public static void CheckCollisions(IEnumerable<KeyValuePair<string, string>> outputs, Func<string, Exception> refuse)
        {
            var seen = new Dictionary<string, KeyValuePair<string, string>>(
                Path.DirectorySeparatorChar == '\\' ? StringComparer.OrdinalIgnoreCase : StringComparer.Ordinal);
            foreach (var o in outputs)
            {
                var full = Path.GetFullPath(o.Value).TrimEnd(Path.DirectorySeparatorChar);
                if (seen.TryGetValue(full, out var first))
                    throw refuse(first.Key == o.Key
                        ? $"{o.Key} would write {o.Value} twice; each output needs its own file"
                        : $"{first.Key} ({first.Value}) and {o.Key} ({o.Value}) are the same file; each output needs its own");
                seen.Add(full, o);
            }
            // A file that another output needs as its folder (--report out with --out out).
            foreach (var o in seen.Values)
                for (var folder = Path.GetDirectoryName(Path.GetFullPath(o.Value)); folder != null; folder = Path.GetDirectoryName(folder))
                    if (seen.TryGetValue(folder.TrimEnd(Path.DirectorySeparatorChar), out var file))
                        throw refuse($"{file.Key} ({file.Value}) is to be a file, but {o.Key} writes {o.Value} inside it; each output needs its own path");
        }

        /// <summary>The output's folder exists, or can be made: its nearest existing ancestor is a
        /// folder (not a file) in which this process may create entries (not /proc, not read-only).
        /// Nothing is created here, so a run refused later leaves no empty folder behind.</summary>
        static void CheckFolderCanBeMade(string output, Func<string, Exception> refuse)
        {
            string full;
            try { full = Path.GetFullPath(output); }
            catch (Exception e) when (e is ArgumentException || e is NotSupportedException || e is PathTooLongException)
            {
                throw refuse($"output '{output}' is not a usable path ({e.Message})");
            }
            var folder = Path.GetDirectoryName(full);
            if (folder == null || Directory.Exists(folder)) return;
            var ancestor = folder;
            while (ancestor != null && !Directory.Exists(ancestor))
            {
                if (File.Exists(ancestor))
                    throw refuse($"cannot write {output}: {ancestor} is a file, so no folder can be made inside it");
                ancestor = Path.GetDirectoryName(ancestor);
            }
            if (ancestor == null) throw refuse($"cannot write {output}: none of its folders exists");
            var probe = Path.Combine(ancestor, ".expression-basis-probe-" + Guid.NewGuid().ToString("N"));
            try
            {
                Directory.CreateDirectory(probe);
                Directory.Delete(probe);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw refuse($"cannot make the folder {folder} for {output}: {ancestor} does not accept new folders ({e.Message})");
            }
        }
    }
}
