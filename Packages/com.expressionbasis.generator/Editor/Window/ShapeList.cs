using System;
using System.Collections.Generic;
using System.IO;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>One source expression: its OBJ asset path and the blendshape name (the file's stem).</summary>
    [Serializable]
    public sealed class ShapeEntry
    {
        public string Name;
        public string AssetPath;
    }

    /// <summary>
    /// The window's list of source expressions: what dropping many OBJ assets adds, and the
    /// reorder and remove buttons. Kept apart from the GUI so its rules are tested: only .obj
    /// files, one entry per file, names from the file stems.
    /// </summary>
    public sealed class ShapeList
    {
        readonly List<ShapeEntry> _entries;

        public ShapeList(List<ShapeEntry> entries) { _entries = entries; }

        public IReadOnlyList<ShapeEntry> Entries => _entries;
        public int Count => _entries.Count;

        public static bool IsObj(string path) =>
            path != null && path.EndsWith(".obj", StringComparison.OrdinalIgnoreCase);

        /// <summary>Adds every OBJ path not yet listed (and not excluded, e.g. the neutrals); returns how many were added.</summary>
        public int AddPaths(IEnumerable<string> paths, ICollection<string> exclude = null)
        {
            int added = 0;
            foreach (var p in paths)
            {
                if (!IsObj(p) || Contains(p) || (exclude != null && exclude.Contains(p))) continue;
                _entries.Add(new ShapeEntry { Name = Path.GetFileNameWithoutExtension(p), AssetPath = p });
                added++;
            }
            return added;
        }

        public bool Contains(string path) => _entries.Exists(e => string.Equals(e.AssetPath, path, StringComparison.Ordinal));

        public void Move(int index, int by)
        {
            int to = index + by;
            if (index < 0 || index >= _entries.Count || to < 0 || to >= _entries.Count) return;
            var e = _entries[index];
            _entries.RemoveAt(index);
            _entries.Insert(to, e);
        }

        public void RemoveAt(int index)
        {
            if (index >= 0 && index < _entries.Count) _entries.RemoveAt(index);
        }

        /// <summary>Names used twice (case-insensitively, as file systems may): blendshape names must be unique.</summary>
        public List<string> DuplicateNames()
        {
            var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            var dup = new List<string>();
            foreach (var e in _entries)
                if (!seen.Add(e.Name) && !dup.Contains(e.Name)) dup.Add(e.Name);
            return dup;
        }
    }
}
