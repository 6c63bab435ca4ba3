using System;
using System.Collections.Generic;
using System.IO;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Vertex counts of OBJ files, cached by path and modification time because the window asks
    /// on every repaint. Counts are the number of `v` lines (what the core's reader counts); a
    /// file that cannot be read gives −1 here, and Generate then reports the reader's error.
    /// </summary>
    public sealed class VertexCountCache
    {
        readonly Dictionary<string, (DateTime time, int count)> _cache = new Dictionary<string, (DateTime, int)>();
        readonly Dictionary<string, string> _errors = new Dictionary<string, string>();
        UnityEngine.Mesh _mesh;
        int _meshCount;

        /// <summary>The reader's "file:line: problem" for a file that failed, else null.</summary>
        public string ErrorOf(string path) => path != null && _errors.TryGetValue(path, out var e) ? e : null;

        /// <summary>Welded vertex count of a Unity mesh, remembered for the last mesh asked about.</summary>
        public int Count(UnityEngine.Mesh mesh)
        {
            if (mesh == null) return -1;
            if (!ReferenceEquals(mesh, _mesh)) { _mesh = mesh; _meshCount = MeshWelder.Weld(mesh).Positions.Length; }
            return _meshCount;
        }

        public int Count(string path)
        {
            if (string.IsNullOrEmpty(path) || !File.Exists(path)) return -1;
            var time = File.GetLastWriteTimeUtc(path);
            if (_cache.TryGetValue(path, out var c) && c.time == time) return c.count;
            int count;
            _errors.Remove(path);
            try { count = ObjMesh.Read(path, keepLayout: false).VertexCount; }
            catch (ObjFormatException e) { count = -1; _errors[path] = e.Message; }
            catch (IOException e) { count = -1; _errors[path] = $"{path}: {e.Message}"; }
            _cache[path] = (time, count);
            return count;
        }
    }
}
