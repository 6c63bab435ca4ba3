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
        // Eight UV channels (Mesh.SetUVs/GetUVs take channel 0–7: Runtime/Export/Graphics/Mesh.cs, both branches).
        Vector2[][] _uvs = NewUvs();
        Vector4[] _tangents = new Vector4[0];
        Color[] _colors = new Color[0];
        Matrix4x4[] _bindposes = new Matrix4x4[0];
        // Bone weights as the engine keeps them: a count per vertex and the influences in order
        // (Mesh.bindings.cs: SetBoneWeights, GetBonesPerVertex, GetAllBoneWeights).
        byte[] _bonesPerVertex = new byte[0];
        BoneWeight1[] _boneWeights = new BoneWeight1[0];

        static Vector2[][] NewUvs()
        {
            var u = new Vector2[8][];
            for (int i = 0; i < 8; i++) u[i] = new Vector2[0];
            return u;
        }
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
            get => (Vector2[])_uvs[0].Clone();
            set => _uvs[0] = CheckLength(value, "uv");
        }

        /// <summary>Mesh.cs: <c>public Vector4[] tangents</c> (a copy either way; the length must be 0 or the vertex count).</summary>
        public Vector4[] tangents
        {
            get => (Vector4[])_tangents.Clone();
            set => _tangents = CheckLength(value, "tangents");
        }

        /// <summary>Mesh.cs: <c>public Color[] colors</c>.</summary>
        public Color[] colors
        {
            get => (Color[])_colors.Clone();
            set => _colors = CheckLength(value, "colors");
        }

        /// <summary>Mesh.bindings.cs: <c>SetBoneWeights(NativeArray&lt;byte&gt; bonesPerVertex,
        /// NativeArray&lt;BoneWeight1&gt; weights)</c>: any number of influences per vertex (sorted by
        /// weight, as Unity requires); empty arrays remove the bone weights.</summary>
        public void SetBoneWeights(Unity.Collections.NativeArray<byte> bonesPerVertex, Unity.Collections.NativeArray<BoneWeight1> weights)
        {
            var counts = bonesPerVertex.ToArray();
            var all = weights.ToArray();
            if (counts.Length != 0 && counts.Length != _vertices.Length)
                throw new ArgumentException("Mesh.SetBoneWeights: bonesPerVertex must have one count per vertex");
            int sum = 0;
            foreach (var c in counts) sum += c;
            if (sum != all.Length) throw new ArgumentException("Mesh.SetBoneWeights: the weights must add up to the bonesPerVertex counts");
            _bonesPerVertex = counts;
            _boneWeights = all;
        }

        /// <summary>Mesh.bindings.cs: the counts per vertex, empty when the mesh has no bone weights.</summary>
        public Unity.Collections.NativeArray<byte> GetBonesPerVertex() => Unity.Collections.NativeArray<byte>.Wrap((byte[])_bonesPerVertex.Clone());

        /// <summary>Mesh.bindings.cs: every influence, vertex by vertex.</summary>
        public Unity.Collections.NativeArray<BoneWeight1> GetAllBoneWeights() => Unity.Collections.NativeArray<BoneWeight1>.Wrap((BoneWeight1[])_boneWeights.Clone());

        /// <summary>Mesh.cs: <c>public BoneWeight[] boneWeights</c>, the four strongest influences per
        /// vertex; setting it replaces every bone weight (an empty array removes them).</summary>
        public BoneWeight[] boneWeights
        {
            get
            {
                if (_bonesPerVertex.Length == 0) return new BoneWeight[0];
                var r = new BoneWeight[_bonesPerVertex.Length];
                int k = 0;
                for (int v = 0; v < r.Length; v++)
                {
                    int n = _bonesPerVertex[v];
                    var w = new BoneWeight();
                    if (n > 0) { w.weight0 = _boneWeights[k].weight; w.boneIndex0 = _boneWeights[k].boneIndex; }
                    if (n > 1) { w.weight1 = _boneWeights[k + 1].weight; w.boneIndex1 = _boneWeights[k + 1].boneIndex; }
                    if (n > 2) { w.weight2 = _boneWeights[k + 2].weight; w.boneIndex2 = _boneWeights[k + 2].boneIndex; }
                    if (n > 3) { w.weight3 = _boneWeights[k + 3].weight; w.boneIndex3 = _boneWeights[k + 3].boneIndex; }
                    r[v] = w;
                    k += n;
                }
                return r;
            }
            set
            {
                if (value == null || value.Length == 0) { _bonesPerVertex = new byte[0]; _boneWeights = new BoneWeight1[0]; return; }
                CheckLength(value, "boneWeights");
                var counts = new byte[value.Length];
                var all = new List<BoneWeight1>();
                for (int v = 0; v < value.Length; v++)
                {
                    var b = value[v];
                    foreach (var (w, i) in new[] { (b.weight0, b.boneIndex0), (b.weight1, b.boneIndex1), (b.weight2, b.boneIndex2), (b.weight3, b.boneIndex3) })
                        if (w > 0) { all.Add(new BoneWeight1 { weight = w, boneIndex = i }); counts[v]++; }
                }
                _bonesPerVertex = counts;
                _boneWeights = all.ToArray();
            }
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
            if (channel < 0 || channel > 7) throw new ArgumentException("The uv index is invalid. Must be in the range 0 to 7.");
            _uvs[channel] = CheckLength(uvs.ToArray(), "uv" + channel);
        }

        public void GetUVs(int channel, List<Vector2> uvs)
        {
            if (channel < 0 || channel > 7) throw new ArgumentException("The uv index is invalid. Must be in the range 0 to 7.");
            uvs.Clear();
            uvs.AddRange(_uvs[channel]);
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

        // Object.Instantiate of a mesh (Scripting Reference, Object.Instantiate: "a copy of the object"):
        // every array (vertices, normals, tangents, colours, all eight UV channels, bind poses,
        // bone weights with any number per vertex), submesh and blend shape frame, copied.
        internal override Object CloneForInstantiate()
        {
            var c = new Mesh
            {
                name = name, hideFlags = hideFlags, indexFormat = indexFormat,
                _vertices = (Vector3[])_vertices.Clone(), _normals = (Vector3[])_normals.Clone(),
                _bindposes = (Matrix4x4[])_bindposes.Clone(),
                _tangents = (Vector4[])_tangents.Clone(), _colors = (Color[])_colors.Clone(),
                _bonesPerVertex = (byte[])_bonesPerVertex.Clone(), _boneWeights = (BoneWeight1[])_boneWeights.Clone(),
            };
            for (int i = 0; i < 8; i++) c._uvs[i] = (Vector2[])_uvs[i].Clone();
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
            _vertices = c._vertices; _normals = c._normals; _uvs = c._uvs; _bindposes = c._bindposes;
            _tangents = c._tangents; _colors = c._colors; _bonesPerVertex = c._bonesPerVertex; _boneWeights = c._boneWeights;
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
