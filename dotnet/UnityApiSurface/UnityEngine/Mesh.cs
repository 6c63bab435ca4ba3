using System;
using System.Collections.Generic;

namespace UnityEngine.Rendering
{
    public enum IndexFormat { UInt16 = 0, UInt32 = 1 }
}

namespace UnityEngine
{
    /// <summary>Surface of UnityEngine.Mesh: stores arrays, submeshes and blend shape frames the
    /// way the engine checks them (lengths, 16-bit index limit), so the glue's output can be
    /// inspected by tests.</summary>
    public sealed class Mesh : Object
    {
        Vector3[] _vertices = new Vector3[0];
        Vector3[] _normals = new Vector3[0];
        Vector2[] _uv = new Vector2[0];
        Matrix4x4[] _bindposes = new Matrix4x4[0];
        readonly List<int[]> _submeshes = new List<int[]> { new int[0] };
        readonly List<Shape> _shapes = new List<Shape>();

        sealed class Shape
        {
            public string Name;
            public readonly List<float> Weights = new List<float>();
            public readonly List<Vector3[]> Vertices = new List<Vector3[]>();
            public readonly List<Vector3[]> Normals = new List<Vector3[]>();
            public readonly List<Vector3[]> Tangents = new List<Vector3[]>();
        }

        public Mesh() { }

        public Rendering.IndexFormat indexFormat { get; set; }

        public int vertexCount => _vertices.Length;

        public Vector3[] vertices
        {
            get => (Vector3[])_vertices.Clone();
            set => _vertices = (Vector3[])value.Clone();
        }

        public Vector3[] normals
        {
            get => (Vector3[])_normals.Clone();
            set => _normals = CheckLength(value, "normals");
        }

        public Vector2[] uv
        {
            get => (Vector2[])_uv.Clone();
            set => _uv = CheckLength(value, "uv");
        }

        /// <summary>Skinning bind poses (one per bone); kept so that tests can see a copy keeps them.</summary>
        public Matrix4x4[] bindposes
        {
            get => (Matrix4x4[])_bindposes.Clone();
            set => _bindposes = value == null ? new Matrix4x4[0] : (Matrix4x4[])value.Clone();
        }

        public int[] triangles
        {
            get
            {
                var all = new List<int>();
                foreach (var s in _submeshes) all.AddRange(s);
                return all.ToArray();
            }
            set
            {
                _submeshes.Clear();
                _submeshes.Add(CheckIndices(value));
            }
        }

        public int subMeshCount
        {
            get => _submeshes.Count;
            set
            {
                while (_submeshes.Count > value) _submeshes.RemoveAt(_submeshes.Count - 1);
                while (_submeshes.Count < value) _submeshes.Add(new int[0]);
            }
        }

        public void SetVertices(Vector3[] inVertices) => vertices = inVertices;
        public void SetVertices(List<Vector3> inVertices) => vertices = inVertices.ToArray();
        public void GetVertices(List<Vector3> vertices) { vertices.Clear(); vertices.AddRange(_vertices); }
        public void SetNormals(Vector3[] inNormals) => normals = inNormals;
        public void SetNormals(List<Vector3> inNormals) => normals = inNormals.ToArray();
        public void SetUVs(int channel, List<Vector2> uvs)
        {
            if (channel != 0) throw new NotSupportedException("the API surface stores UV channel 0 only");
            uv = uvs.ToArray();
        }

        public int[] GetTriangles(int submesh) => (int[])SubMesh(submesh).Clone();

        // Unity's overloads: its [DefaultValue] attributes are not C# defaults, so every parameter
        // of these is required.
        public void SetTriangles(int[] triangles, int submesh) => SetTriangles(triangles, submesh, true, 0);
        public void SetTriangles(int[] triangles, int submesh, bool calculateBounds) => SetTriangles(triangles, submesh, calculateBounds, 0);
        public void SetTriangles(int[] triangles, int submesh, bool calculateBounds, int baseVertex)
        {
            SubMesh(submesh);
            var t = new int[triangles.Length];
            for (int i = 0; i < t.Length; i++) t[i] = triangles[i] + baseVertex;
            _submeshes[submesh] = CheckIndices(t);
        }
        public void SetTriangles(List<int> triangles, int submesh) => SetTriangles(triangles.ToArray(), submesh);

        /// <summary>Area-weighted face normals summed per vertex, as the engine's (no welding).</summary>
        public void RecalculateNormals()
        {
            var n = new Vector3[_vertices.Length];
            foreach (var s in _submeshes)
                for (int i = 0; i + 2 < s.Length; i += 3)
                {
                    var f = Vector3.Cross(_vertices[s[i + 1]] - _vertices[s[i]], _vertices[s[i + 2]] - _vertices[s[i]]);
                    n[s[i]] += f; n[s[i + 1]] += f; n[s[i + 2]] += f;
                }
            for (int i = 0; i < n.Length; i++) n[i] = n[i].normalized;
            _normals = n;
        }

        public void RecalculateBounds() { }

        public int blendShapeCount => _shapes.Count;
        public void ClearBlendShapes() => _shapes.Clear();
        public string GetBlendShapeName(int shapeIndex) => ShapeAt(shapeIndex).Name;
        public int GetBlendShapeIndex(string blendShapeName) => _shapes.FindIndex(s => s.Name == blendShapeName);
        public int GetBlendShapeFrameCount(int shapeIndex) => ShapeAt(shapeIndex).Weights.Count;
        public float GetBlendShapeFrameWeight(int shapeIndex, int frameIndex) => ShapeAt(shapeIndex).Weights[frameIndex];

        public void GetBlendShapeFrameVertices(int shapeIndex, int frameIndex, Vector3[] deltaVertices, Vector3[] deltaNormals, Vector3[] deltaTangents)
        {
            var s = ShapeAt(shapeIndex);
            if (deltaVertices != null) Array.Copy(s.Vertices[frameIndex], deltaVertices, _vertices.Length);
            if (deltaNormals != null) Array.Copy(s.Normals[frameIndex] ?? new Vector3[_vertices.Length], deltaNormals, _vertices.Length);
            if (deltaTangents != null) Array.Copy(s.Tangents[frameIndex] ?? new Vector3[_vertices.Length], deltaTangents, _vertices.Length);
        }

        public void AddBlendShapeFrame(string shapeName, float frameWeight, Vector3[] deltaVertices, Vector3[] deltaNormals, Vector3[] deltaTangents)
        {
            if (deltaVertices == null || deltaVertices.Length != _vertices.Length)
                throw new ArgumentException("Mesh.AddBlendShapeFrame: delta vertices must match the vertex count");
            if (deltaNormals != null && deltaNormals.Length != _vertices.Length)
                throw new ArgumentException("Mesh.AddBlendShapeFrame: delta normals must match the vertex count");
            var s = _shapes.Find(x => x.Name == shapeName);
            if (s == null) { s = new Shape { Name = shapeName }; _shapes.Add(s); }
            else if (frameWeight <= s.Weights[s.Weights.Count - 1])
                throw new ArgumentException("Mesh.AddBlendShapeFrame: frame weights must increase");
            s.Weights.Add(frameWeight);
            s.Vertices.Add((Vector3[])deltaVertices.Clone());
            s.Normals.Add((Vector3[])deltaNormals?.Clone());
            s.Tangents.Add((Vector3[])deltaTangents?.Clone());
        }

        // Object.Instantiate of a mesh: every array, submesh and blend shape frame, copied.
        internal override Object CloneForInstantiate()
        {
            var c = new Mesh
            {
                name = name, hideFlags = hideFlags, indexFormat = indexFormat,
                _vertices = (Vector3[])_vertices.Clone(), _normals = (Vector3[])_normals.Clone(),
                _uv = (Vector2[])_uv.Clone(), _bindposes = (Matrix4x4[])_bindposes.Clone(),
            };
            c._submeshes.Clear();
            foreach (var t in _submeshes) c._submeshes.Add((int[])t.Clone());
            foreach (var sh in _shapes)
            {
                var d = new Shape { Name = sh.Name };
                d.Weights.AddRange(sh.Weights);
                foreach (var v in sh.Vertices) d.Vertices.Add((Vector3[])v.Clone());
                foreach (var n in sh.Normals) d.Normals.Add((Vector3[])n?.Clone());
                foreach (var t in sh.Tangents) d.Tangents.Add((Vector3[])t?.Clone());
                c._shapes.Add(d);
            }
            return c;
        }

        // EditorUtility.CopySerialized into this mesh: it takes the other's data (and name) and
        // stays the same object, so every reference to it sees the new data.
        internal override void CopySerializedFrom(Object source)
        {
            var c = (Mesh)source.CloneForInstantiate();
            name = c.name;
            indexFormat = c.indexFormat;
            _vertices = c._vertices; _normals = c._normals; _uv = c._uv; _bindposes = c._bindposes;
            _submeshes.Clear(); _submeshes.AddRange(c._submeshes);
            _shapes.Clear(); _shapes.AddRange(c._shapes);
        }

        Shape ShapeAt(int i)
        {
            if (i < 0 || i >= _shapes.Count) throw new ArgumentOutOfRangeException(nameof(i));
            return _shapes[i];
        }

        int[] SubMesh(int submesh)
        {
            if (submesh < 0 || submesh >= _submeshes.Count)
                throw new IndexOutOfRangeException("Specified sub mesh is out of range.");
            return _submeshes[submesh];
        }

        T[] CheckLength<T>(T[] value, string what)
        {
            if (value.Length != 0 && value.Length != _vertices.Length)
                throw new ArgumentException($"Mesh.{what} is out of bounds: the supplied array needs to be the same size as the Mesh.vertices array");
            return (T[])value.Clone();
        }

        // The engine refuses indices past the vertex array, and past 65,535 with 16-bit indices.
        int[] CheckIndices(int[] t)
        {
            int limit = indexFormat == Rendering.IndexFormat.UInt16 ? Math.Min(_vertices.Length, 65536) : _vertices.Length;
            foreach (int i in t)
                if (i < 0 || i >= limit)
                    throw new ArgumentException($"Mesh.SetTriangles: index {i} is out of bounds ({_vertices.Length} vertices, {indexFormat})");
            return (int[])t.Clone();
        }
    }
}
