using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Threading;

namespace ExpressionBasis.IO
{
    /// <summary>
    /// Outputs are written whole or not at all: to a temporary file beside the target, then
    /// renamed over it, so a crash or a cancel never leaves half a file. Text is UTF-8 without a
    /// byte-order mark; bytes that a reader kept because they were not UTF-8 (<see cref="RawUtf8"/>)
    /// are written back as they were.
    /// <para>
    /// A temporary is named <c>.&lt;name&gt;.&lt;pid&gt;&lt;random&gt;.tmp</c> (16 lowercase hex
    /// digits: this process's id, then 8 random ones). A process killed mid-write leaves it behind
    /// (issue 7: seven after one kill, kept forever). <see cref="DeleteOwnTemporaries"/> is for a
    /// signal handler: it deletes this process's temporaries while their writes are in progress,
    /// and those writes then fail with <see cref="OperationCanceledException"/>.
    /// <see cref="RemoveStaleTemporaries(string, IEnumerable{string})"/> is for a later run: it
    /// deletes the temporaries of its outputs that a dead writer left.
    /// </para>
    /// </summary>
    public static class AtomicFile
    {
        /// <summary>A temporary written to more recently than this is never stale: it may be
        /// another process's write between its creation and its lock, or between its last byte
        /// and its rename (microseconds each), or a write on a file system without locks.</summary>
        public static readonly TimeSpan StaleAfter = TimeSpan.FromSeconds(10);

        /// <summary>A temporary whose writer's process id is alive is left alone for this long
        /// (the id may since belong to another program: then it goes after a day).</summary>
        public static readonly TimeSpan LiveWriterGrace = TimeSpan.FromDays(1);

        /// <summary>This process's temporaries with a write in progress, by full path.</summary>
        static readonly ConcurrentDictionary<string, Temporary> Live = new ConcurrentDictionary<string, Temporary>(StringComparer.Ordinal);

        static readonly int OwnPid = CurrentPid();

        /// <summary>On Windows the temporary is shared for deletion only, so that
        /// <see cref="DeleteOwnTemporaries"/> can delete it while it is being written; on Unix a
        /// file is deleted whatever its handles, and FileShare.None takes the advisory lock (flock)
        /// that tells <see cref="RemoveStaleTemporaries(string, IEnumerable{string})"/> a writer
        /// still holds it.</summary>
        static readonly FileShare TemporaryShare = RuntimeInformation.IsOSPlatform(OSPlatform.Windows) ? FileShare.Delete : FileShare.None;

        sealed class Temporary
        {
            /// <summary>Set by <see cref="DeleteOwnTemporaries"/>; read and written under the
            /// object's lock, as are the creation and the rename of the file.</summary>
            public bool Revoked, Renamed;
        }

        public static void WriteAllText(string path, string text) => WriteAllText(path, text, CancellationToken.None);

        public static void WriteAllText(string path, string text, CancellationToken cancel) => Write(path, w => w.Write(text), cancel);

        /// <summary>Streams the content through a writer into the temporary file, then renames it.</summary>
        public static void Write(string path, Action<TextWriter> write) => Write(path, write, CancellationToken.None);

        /// <summary>As <see cref="Write(string, Action{TextWriter})"/>; once <paramref name="cancel"/>
        /// is cancelled no temporary is created and none is renamed (OperationCanceledException),
        /// so a signal handler that cancels before <see cref="DeleteOwnTemporaries"/> leaves none.</summary>
        public static void Write(string path, Action<TextWriter> write, CancellationToken cancel) => Commit(path, cancel, stream =>
        {
            using (var writer = new StreamWriter(stream, RawUtf8.Encoding, 1 << 16))
                write(writer);
        });

        /// <summary>As <see cref="Write(string, Action{TextWriter})"/>, for content written as bytes
        /// (<see cref="Meshes.ObjFileWriter"/>): <paramref name="write"/> gets the temporary's stream.</summary>
        public static void WriteStream(string path, Action<Stream> write) => Commit(path, CancellationToken.None, stream =>
        {
            using (stream) write(stream);
        });

        public static void WriteBytes(string path, byte[] bytes) => WriteBytes(path, bytes, CancellationToken.None);

        public static void WriteBytes(string path, byte[] bytes, CancellationToken cancel) => Commit(path, cancel, stream =>
        {
            using (stream) stream.Write(bytes, 0, bytes.Length);
        });

        /// <summary>The temporary's file name for an output named <paramref name="fileName"/>.</summary>
        static string TemporaryName(string fileName) =>
            "." + fileName + "." + OwnPid.ToString("x8", CultureInfo.InvariantCulture) + Guid.NewGuid().ToString("N").Substring(0, 8) + ".tmp";

        /// <summary><paramref name="fill"/> writes the content to the stream and disposes it.</summary>
        static void Commit(string path, CancellationToken cancel, Action<Stream> fill)
        {
            var full = Path.GetFullPath(path);
            var dir = Path.GetDirectoryName(full);
            if (!string.IsNullOrEmpty(dir)) Directory.CreateDirectory(dir);
            var temp = Path.Combine(dir ?? ".", TemporaryName(Path.GetFileName(full)));
            var entry = new Temporary();
            Live[temp] = entry;
            try
            {
                FileStream stream;
                lock (entry)
                {
                    Stop(entry, cancel);
                    stream = new FileStream(temp, FileMode.CreateNew, FileAccess.Write, TemporaryShare, 1 << 16);
                }
                try { fill(stream); }
                finally { stream.Dispose(); }
                lock (entry)
                {
                    Stop(entry, cancel);
                    if (File.Exists(full)) File.Replace(temp, full, null);
                    else File.Move(temp, full);
                    entry.Renamed = true;
                }
            }
            catch
            {
                try { if (File.Exists(temp)) File.Delete(temp); }
                catch (IOException) { }
                catch (UnauthorizedAccessException) { }
                throw;
            }
            finally
            {
                Live.TryRemove(temp, out _);
            }
        }

        static void Stop(Temporary entry, CancellationToken cancel)
        {
            if (entry.Revoked) throw new OperationCanceledException("stopped: the output's temporary file was deleted (the process is being stopped)");
            cancel.ThrowIfCancellationRequested();
        }

        /// <summary>
        /// Deletes the temporaries of this process's writes in progress; each of those writes then
        /// fails with <see cref="OperationCanceledException"/> and renames nothing. Safe to call from
        /// any thread (a signal handler) while writes run; a write that has already renamed its file
        /// keeps it (it is whole). It does not stop writes that start afterwards: cancel the token
        /// given to <see cref="Write(string, Action{TextWriter}, CancellationToken)"/> first, and then
        /// no write can create a temporary that this call does not see. Returns how many files it deleted.
        /// </summary>
        public static int DeleteOwnTemporaries()
        {
            int deleted = 0;
            foreach (var pair in Live)
            {
                lock (pair.Value)
                {
                    pair.Value.Revoked = true;
                    if (pair.Value.Renamed) continue;
                    try
                    {
                        if (File.Exists(pair.Key))
                        {
                            File.Delete(pair.Key);
                            deleted++;
                        }
                    }
                    catch (IOException) { }
                    catch (UnauthorizedAccessException) { }
                }
            }
            return deleted;
        }

        /// <summary>
        /// Deletes, in <paramref name="folder"/>, the temporaries that a killed or crashed writer left
        /// for the outputs named <paramref name="outputNames"/> (file names, as about to be written),
        /// and only those: files named exactly <c>.&lt;name&gt;.&lt;8 or 16 lowercase hex digits&gt;.tmp</c>
        /// (8: this class's naming before issue 7) that are
        /// <list type="bullet">
        /// <item>not this process's writes in progress;</item>
        /// <item>not written to for <see cref="StaleAfter"/>;</item>
        /// <item>not of a writer whose process id (in the name) is alive, unless older than
        /// <see cref="LiveWriterGrace"/> (the id reused);</item>
        /// <item>not open in any process: the file is opened exclusively (on Unix, an exclusive
        /// flock, which a writer's FileShare.None holds until it closes) and deleted on close.</item>
        /// </list>
        /// So another run writing the same outputs at the same moment, on this machine or (through
        /// the lock and the age) another one, keeps its temporaries. Never throws for a file it
        /// cannot read or delete; returns how many files it deleted (0 for a missing folder).
        /// </summary>
        public static int RemoveStaleTemporaries(string folder, IEnumerable<string> outputNames)
        {
            if (folder == null || outputNames == null) return 0;
            var names = new HashSet<string>(outputNames.Where(n => !string.IsNullOrEmpty(n)), StringComparer.Ordinal);
            if (names.Count == 0 || !Directory.Exists(folder)) return 0;
            List<string> files;
            try { files = Directory.EnumerateFiles(folder, ".*.tmp").ToList(); }
            catch (IOException) { return 0; }
            catch (UnauthorizedAccessException) { return 0; }
            int removed = 0;
            var now = DateTime.UtcNow;
            foreach (var file in files)
            {
                if (!IsTemporaryOf(Path.GetFileName(file), names, out int pid)) continue;
                string full;
                try { full = Path.GetFullPath(file); }
                catch (Exception e) when (e is ArgumentException || e is NotSupportedException || e is PathTooLongException) { continue; }
                if (Live.ContainsKey(full)) continue;
                TimeSpan age;
                try { age = now - File.GetLastWriteTimeUtc(full); }
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException) { continue; }
                if (age < StaleAfter) continue;
                if (pid != 0 && pid != OwnPid && IsAlive(pid) && age < LiveWriterGrace) continue;
                if (DeleteIfUnused(full)) removed++;
            }
            return removed;
        }

        /// <summary><see cref="RemoveStaleTemporaries(string, IEnumerable{string})"/> for outputs given
        /// as paths, in whatever folders they are.</summary>
        public static int RemoveStaleTemporaries(IEnumerable<string> outputPaths)
        {
            if (outputPaths == null) return 0;
            int removed = 0;
            var byFolder = new Dictionary<string, List<string>>(StringComparer.Ordinal);
            foreach (var path in outputPaths)
            {
                if (string.IsNullOrEmpty(path)) continue;
                string full;
                try { full = Path.GetFullPath(path); }
                catch (Exception e) when (e is ArgumentException || e is NotSupportedException || e is PathTooLongException) { continue; }
                var folder = Path.GetDirectoryName(full);
                if (folder == null) continue;
                if (!byFolder.TryGetValue(folder, out var names)) byFolder[folder] = names = new List<string>();
                names.Add(Path.GetFileName(full));
            }
            foreach (var pair in byFolder) removed += RemoveStaleTemporaries(pair.Key, pair.Value);
            return removed;
        }

        /// <summary>True when <paramref name="file"/> is exactly ".&lt;name&gt;.&lt;hex&gt;.tmp" for one of
        /// <paramref name="names"/>, hex being 8 or 16 lowercase hex digits; <paramref name="pid"/> is
        /// the writer's process id for 16, 0 (unknown) for 8.</summary>
        internal static bool IsTemporaryOf(string file, HashSet<string> names, out int pid)
        {
            pid = 0;
            const string suffix = ".tmp";
            if (file.Length < 1 + 1 + 1 + 8 + suffix.Length || file[0] != '.' || !file.EndsWith(suffix, StringComparison.Ordinal)) return false;
            var core = file.Substring(1, file.Length - 1 - suffix.Length);
            int dot = core.LastIndexOf('.');
            if (dot <= 0) return false;
            var hex = core.Substring(dot + 1);
            if (hex.Length != 8 && hex.Length != 16) return false;
            foreach (char c in hex)
                if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
            if (!names.Contains(core.Substring(0, dot))) return false;
            if (hex.Length == 16 && uint.TryParse(hex.Substring(0, 8), NumberStyles.AllowHexSpecifier, CultureInfo.InvariantCulture, out uint p) && p <= int.MaxValue)
                pid = (int)p;
            return true;
        }

        /// <summary>Opens the file exclusively and deletes it on close; false when some process has
        /// it open (sharing violation or lock) or it is gone or protected.</summary>
        static bool DeleteIfUnused(string file)
        {
            try
            {
                using (new FileStream(file, FileMode.Open, FileAccess.ReadWrite, FileShare.None, 1, FileOptions.DeleteOnClose)) { }
                return !File.Exists(file);
            }
            catch (IOException) { return false; }
            catch (UnauthorizedAccessException) { return false; }
        }

        /// <summary>Whether a process with this id runs here; true when that cannot be told (the
        /// safe side: its temporaries are kept).</summary>
        static bool IsAlive(int pid)
        {
            try
            {
                using (var p = Process.GetProcessById(pid)) return !p.HasExited;
            }
            catch (ArgumentException) { return false; }           // no such process
            catch (InvalidOperationException) { return false; }   // it has exited
            catch (Exception) { return true; }                    // not supported here
        }

        static int CurrentPid()
        {
            try { using (var p = Process.GetCurrentProcess()) return p.Id; }
            catch (Exception) { return 0; }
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
