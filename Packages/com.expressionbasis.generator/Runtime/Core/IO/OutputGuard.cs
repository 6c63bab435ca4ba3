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
            foreach (var output in outputs)
            {
                if (Directory.Exists(output)) throw refuse($"output {output} is a folder; a file is to be written there");
                foreach (var input in inputs)
                    if (AtomicFile.SamePath(output, input))
                        throw refuse($"output {output} would overwrite the input {input}; choose another output");
            }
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
    }
}
