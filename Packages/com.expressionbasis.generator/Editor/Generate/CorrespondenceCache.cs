using System;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Keeps the correspondence (the core's map file, <see cref="MapFile"/>) of each
    /// (source mesh, target mesh, markers, correspondence options) so that Generate computes it
    /// once and reuses it. In Unity the folder is the project's <c>Library/ExpressionBasis/Maps</c>
    /// (Unity's own cache folder, not versioned); deleting it only costs a recomputation.
    /// <para>The file name is a SHA-256 over everything the correspondence depends on: both
    /// meshes' fingerprints (<see cref="MeshFingerprint"/>) and their triangles and positions (the
    /// fingerprint covers the topology only, and a moved vertex changes the fit), the marker pairs
    /// (<see cref="MarkerSet.ToJson"/>) and every <see cref="CorrespondenceOptions"/> value that
    /// shapes the map (not <see cref="CorrespondenceOptions.RequireAllPieces"/>: a run it does not
    /// refuse gets the same map without it). A hit
    /// is loaded with <see cref="MapFile.Read"/> (which checks the fingerprints again); a file that
    /// cannot be read or does not fit is deleted and the map recomputed, never an error.
    /// Files are written whole (<see cref="AtomicFile"/>); a cache that cannot be written is
    /// skipped. Plain .NET, no engine: the folder is given, so tests use a temporary one.</para>
    /// </summary>
    public sealed class CorrespondenceCache : ICorrespondenceCache
    {
        /// <summary>Relative to the Unity project's root (the editor's working directory).</summary>
        public const string ProjectFolder = "Library/ExpressionBasis/Maps";

        /// <summary>Part of every key: raise it when the correspondence's algorithm changes, so that
        /// maps made by an older package are not reused.</summary>
        const string KeyVersion = "expression-basis-map-cache 3"; // 2: unmarked pieces left out, coverage rings; 3: unsure suggested markers not held

        public string Folder { get; }

        /// <summary>The most map files kept; the least recently used beyond it are deleted.</summary>
        public int MaxEntries { get; set; } = 16;

        public CorrespondenceCache(string folder)
        {
            if (string.IsNullOrEmpty(folder)) throw new ArgumentException("the cache folder is required", nameof(folder));
            Folder = Path.GetFullPath(folder);
        }

        /// <summary>The project's cache, <c>&lt;project&gt;/Library/ExpressionBasis/Maps</c>.</summary>
        public static CorrespondenceCache ForProject() =>
            new CorrespondenceCache(Path.Combine(Directory.GetCurrentDirectory(), ProjectFolder));

        public string PathOf(string key) => Path.Combine(Folder, key + ".json");

        /// <summary>The cache key (lowercase hex) of a correspondence between these meshes from these markers.</summary>
        public static string Key(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                 MarkerSet markers, CorrespondenceOptions options)
        {
            if (markers == null) throw new ArgumentNullException(nameof(markers));
            options ??= new CorrespondenceOptions();
            using (var sha = SHA256.Create())
            using (var stream = new MemoryStream())
            {
                using (var w = new BinaryWriter(stream, new UTF8Encoding(false), leaveOpen: true))
                {
                    w.Write(KeyVersion);
                    w.Write(MapFile.Format);
                    w.Write(MapFile.Version);
                    Mesh(w, source, sourceTriangles);
                    Mesh(w, target, targetTriangles);
                    w.Write(markers.ToJson());
                    w.Write(string.Join(" ", new[] { options.SmoothnessWeight, options.IdentityWeight, options.MaxDistance }
                        .Concat(options.ClosestPointWeights ?? new double[0])
                        .Select(d => d.ToString("R", CultureInfo.InvariantCulture))));
                    w.Write(options.ClosestPointWeights?.Length ?? -1);
                    w.Write(options.Align);
                    w.Write(options.CoverageRings);
                    w.Write(options.HoldMarkers);
                    w.Write(options.MinHeldConfidence); // which suggested markers are held (their confidences are in the markers' JSON)
                }
                stream.Position = 0;
                var hash = sha.ComputeHash(stream);
                var sb = new StringBuilder(hash.Length * 2);
                foreach (byte b in hash) sb.Append(b.ToString("x2", CultureInfo.InvariantCulture));
                return sb.ToString();
            }
        }

        static void Mesh(BinaryWriter w, Vec3[] positions, int[] triangles)
        {
            var f = MeshFingerprint.Of(positions.Length, triangles);
            w.Write(f.Vertices);
            w.Write(f.Triangles);
            w.Write(f.Hash);
            w.Write(triangles.Length);
            foreach (int i in triangles) w.Write(i);
            foreach (var p in positions)
            {
                w.Write(p.X);
                w.Write(p.Y);
                w.Write(p.Z);
            }
        }

        /// <summary>The cached map for <paramref name="key"/>, or null when there is none. A file
        /// that is corrupt, of another version, or made for other meshes is deleted.</summary>
        public MeshCorrespondence TryLoad(string key, MeshFingerprint source, MeshFingerprint target)
        {
            string path = PathOf(key);
            if (!File.Exists(path)) return null;
            try
            {
                var c = MapFile.Read(path, source, target);
                Touch(path);
                return c;
            }
            catch (Exception)
            {
                // Corrupt, truncated by hand, another format version or other meshes: recompute.
                Delete(path);
                return null;
            }
        }

        /// <summary>Writes the map under <paramref name="key"/>; returns null, or why the cache could
        /// not be written (the run goes on without it).</summary>
        public string Store(string key, MeshCorrespondence c)
        {
            try
            {
                AtomicFile.WriteAllText(PathOf(key), MapFile.ToJson(c));
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is NotSupportedException)
            {
                return e.Message;
            }
            Prune();
            return null;
        }

        /// <summary>The cached map when there is one, else <paramref name="compute"/>'s, stored for
        /// next time. Exceptions of the computation (bad markers, cancellation) pass through and
        /// nothing is stored.</summary>
        public MeshCorrespondence GetOrCompute(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                               MarkerSet markers, CorrespondenceOptions options,
                                               Func<MeshCorrespondence> compute, out CorrespondenceCacheUse use)
        {
            string key = Key(source, sourceTriangles, target, targetTriangles, markers, options);
            use = new CorrespondenceCacheUse { File = PathOf(key) };
            var cached = TryLoad(key, MeshFingerprint.Of(source.Length, sourceTriangles), MeshFingerprint.Of(target.Length, targetTriangles));
            if (cached != null) { use.Reused = true; return cached; }
            var c = compute();
            use.StoreFailure = Store(key, c);
            return c;
        }

        /// <summary>Copies the cached map for <paramref name="key"/> to <paramref name="destination"/>
        /// (whole, with its rounds) for <c>expression-basis generate --map</c>; false when none is
        /// cached (or the cached one was unusable, and is now deleted).</summary>
        public bool Export(string key, MeshFingerprint source, MeshFingerprint target, string destination)
        {
            if (TryLoad(key, source, target) == null) return false;
            AtomicFile.WriteAllText(destination, File.ReadAllText(PathOf(key)));
            return true;
        }

        void Prune()
        {
            try
            {
                var files = new DirectoryInfo(Folder).GetFiles("*.json")
                    .OrderByDescending(f => f.LastWriteTimeUtc).Skip(Math.Max(1, MaxEntries)).ToList();
                foreach (var f in files) Delete(f.FullName);
            }
            catch (IOException) { }
            catch (UnauthorizedAccessException) { }
        }

        static void Touch(string path)
        {
            try { File.SetLastWriteTimeUtc(path, DateTime.UtcNow); }
            catch (IOException) { }
            catch (UnauthorizedAccessException) { }
        }

        static void Delete(string path)
        {
            try { File.Delete(path); }
            catch (IOException) { }
            catch (UnauthorizedAccessException) { }
        }
    }
}
