using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Meshes
{
    /// <summary>Accumulates what the reader (or a generator) finds and fans polygons into
    /// triangles for the math.</summary>
    internal sealed class ObjMeshBuilder
    {
        string _name;
        readonly List<Vec3> _positions = new List<Vec3>();
        readonly List<double> _texCoords = new List<double>();
        readonly List<Vec3> _normals = new List<Vec3>();
        // Face starts and corners' positions as growing arrays, so that the coordinate check reads
        // them where they are (a source expression's faces are needed for nothing else).
        readonly GrowingInts _faceStart = new GrowingInts(16), _cornerP = new GrowingInts(16);
        readonly List<int> _cornerT = new List<int>(), _cornerN = new List<int>();
        readonly List<int> _faceLine = new List<int>(), _faceMaterial = new List<int>();
        readonly List<string> _materials = new List<string>();
        readonly Dictionary<string, int> _materialIndex = new Dictionary<string, int>();
        int _currentMaterial = -1;
        readonly List<int> _faceGroup = new List<int>();
        readonly List<string> _groups = new List<string>();
        readonly Dictionary<string, int> _groupIndex = new Dictionary<string, int>();
        int _currentGroup = -1;

        public ObjMeshBuilder(string name) { _name = name; _faceStart.Add(0); }

        /// <summary><paramref name="statements"/>: about how many vertices and faces to make room for.</summary>
        public ObjMeshBuilder(string name, int statements)
        {
            _name = name;
            _faceStart.Add(0);
            int n = Math.Max(16, statements);
            _positions.Capacity = n / 2;
            _texCoords.Capacity = n;
            _faceStart.Reserve(n / 2);
            _cornerP.Reserve(2 * n);
            _cornerT.Capacity = _cornerN.Capacity = 2 * n;
            _faceLine.Capacity = _faceMaterial.Capacity = _faceGroup.Capacity = n / 2;
        }

        /// <summary>Empties the builder for another file, keeping its lists' room (a reader of many
        /// files of one size then allocates them once).</summary>
        public void Clear(string name) => Clear(name, false);

        /// <param name="positionsOnly">Keep only what <see cref="CheckedPositions"/> needs:
        /// texture coordinates and normals are counted, corners' texture and normal indices
        /// checked against those counts, and nothing else stored (a source expression's read).</param>
        public void Clear(string name, bool positionsOnly)
        {
            _positionsOnly = positionsOnly;
            _texCoordCount = _normalCount = 0;
            _largestT = _largestN = -1;
            _name = name;
            _positions.Clear(); _texCoords.Clear(); _normals.Clear();
            _faceStart.Clear(); _faceStart.Add(0);
            _cornerP.Clear(); _cornerT.Clear(); _cornerN.Clear();
            _faceLine.Clear(); _faceMaterial.Clear(); _faceGroup.Clear();
            _materials.Clear(); _materialIndex.Clear(); _currentMaterial = -1;
            _groups.Clear(); _groupIndex.Clear(); _currentGroup = -1;
        }

        bool _positionsOnly;
        int _texCoordCount, _normalCount, _largestT, _largestN; // for positions only

        public int FaceCount => _faceStart.Count - 1;

        /// <summary>Whether every corner's indices lie within what the file defines (forward
        /// references are checked once all of it is read).</summary>
        public bool CornersInRange()
        {
            int positions = _positions.Count, texCoords = TexCoordCount, normals = NormalCount;
            if (_positionsOnly)
            {
                if (_largestT >= texCoords || _largestN >= normals) return false;
                var corners = _cornerP.Items;
                for (int c = 0; c < _cornerP.Count; c++)
                    if (corners[c] >= positions) return false;
                return true;
            }
            for (int c = 0; c < _cornerP.Count; c++)
                if (_cornerP.Items[c] >= positions || _cornerT[c] >= texCoords || _cornerN[c] >= normals) return false;
            return true;
        }

        /// <summary>Only what a source expression's read needs, its positions, where their
        /// coordinates are within <see cref="CoordinateRange"/> (checked against the faces as read,
        /// without building them); null where they are not (the text path then names the line).</summary>
        public Vec3[] CheckedPositions()
        {
            var positions = _positions.ToArray();
            return CoordinateRange.Within(positions, _faceStart.Items, FaceCount, _cornerP.Items) ? positions : null;
        }

        public int PositionCount => _positions.Count;
        public int TexCoordCount => _positionsOnly ? _texCoordCount : _texCoords.Count / 2;
        public int NormalCount => _positionsOnly ? _normalCount : _normals.Count;

        public void AddPosition(Vec3 p) => _positions.Add(p);

        public void AddTexCoord(double u, double v)
        {
            if (_positionsOnly) { _texCoordCount++; return; }
            _texCoords.Add(u); _texCoords.Add(v);
        }

        public void AddNormal(Vec3 n)
        {
            if (_positionsOnly) { _normalCount++; return; }
            _normals.Add(n);
        }

        /// <summary>Materials are told apart by the name as read (bytes that were not UTF-8 kept,
        /// see IO.RawUtf8) and listed in <see cref="ObjMesh.Materials"/> as valid Unicode (each such
        /// byte U+FFFD), since those names go into glTF and Unity.</summary>
        public void UseMaterial(string name)
        {
            if (_positionsOnly) return;
            if (!_materialIndex.TryGetValue(name, out int i))
            {
                i = _materials.Count;
                _materials.Add(ExpressionBasis.IO.RawUtf8.Displayable(name));
                _materialIndex.Add(name, i);
            }
            _currentMaterial = i;
        }

        public void UseGroup(string name)
        {
            if (_positionsOnly) return;
            if (name.Length == 0) { _currentGroup = -1; return; }
            if (!_groupIndex.TryGetValue(name, out int i))
            {
                i = _groups.Count;
                _groups.Add(name);
                _groupIndex.Add(name, i);
            }
            _currentGroup = i;
        }

        public void AddFace(IReadOnlyList<int> positions, IReadOnlyList<int> texCoords, IReadOnlyList<int> normals, int line)
        {
            for (int k = 0; k < positions.Count; k++)
            {
                _cornerP.Add(positions[k]);
                _cornerT.Add(texCoords != null ? texCoords[k] : -1);
                _cornerN.Add(normals != null ? normals[k] : -1);
            }
            _faceStart.Add(_cornerP.Count);
            _faceLine.Add(line);
            _faceMaterial.Add(_currentMaterial);
            _faceGroup.Add(_currentGroup);
        }

        public void AddCorner(int p, int t, int n)
        {
            _cornerP.Add(p);
            if (_positionsOnly)
            {
                if (t > _largestT) _largestT = t;
                if (n > _largestN) _largestN = n;
                return;
            }
            _cornerT.Add(t); _cornerN.Add(n);
        }

        public void EndFace(int line)
        {
            _faceStart.Add(_cornerP.Count);
            if (_positionsOnly) return;
            _faceLine.Add(line);
            _faceMaterial.Add(_currentMaterial);
            _faceGroup.Add(_currentGroup);
        }

        public ObjMesh Build(IReadOnlyList<ObjLine> layout)
        {
            var faceStart = _faceStart.ToArray();
            var cornerP = _cornerP.ToArray();
            int triangleCount = 0;
            for (int f = 0; f + 1 < faceStart.Length; f++) triangleCount += faceStart[f + 1] - faceStart[f] - 2;
            var triangles = new int[3 * triangleCount];
            var triangleFace = new int[triangleCount];
            int t = 0;
            for (int f = 0; f + 1 < faceStart.Length; f++)
            {
                int a = faceStart[f];
                for (int k = a + 1; k + 1 < faceStart[f + 1]; k++, t++)
                {
                    triangles[3 * t] = cornerP[a];
                    triangles[3 * t + 1] = cornerP[k];
                    triangles[3 * t + 2] = cornerP[k + 1];
                    triangleFace[t] = f;
                }
            }
            return new ObjMesh
            {
                Name = _name,
                Positions = _positions.ToArray(),
                TexCoords = _texCoords.ToArray(),
                Normals = _normals.ToArray(),
                FaceStart = faceStart,
                CornerPosition = cornerP,
                CornerTexCoord = _cornerT.ToArray(),
                CornerNormal = _cornerN.ToArray(),
                FaceLine = _faceLine.ToArray(),
                FaceMaterial = _faceMaterial.ToArray(),
                Materials = _materials.ToArray(),
                FaceGroup = _faceGroup.ToArray(),
                Groups = _groups.ToArray(),
                Triangles = triangles,
                TriangleFace = triangleFace,
                Layout = layout,
            };
        }
    }
}
