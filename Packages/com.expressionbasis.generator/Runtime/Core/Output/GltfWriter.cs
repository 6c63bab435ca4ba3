using System;
using System.Collections.Generic;
using System.IO;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Output
{
    /// <summary>
    /// The target and its expression basis as one glTF 2.0 file (buffer embedded as base64): the
    /// neutral mesh with one morph target per expression (position deltas) and their names in
    /// mesh.extras.targetNames, as Blender, three.js and glTFast read them. One glTF vertex per OBJ
    /// position, so the file has no UVs (OBJ UV seams would split vertices).
    /// </summary>
    public static class GltfWriter
    {
        public static string Write(ObjMesh target, IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            int n = target.VertexCount;
            int indexBytes = target.Triangles.Length * 4;
            int positionBytes = n * 12;
            var stream = new MemoryStream();
            var bw = new BinaryWriter(stream);
            foreach (var i in target.Triangles) bw.Write((uint)i);
            WriteFloats(bw, target.Positions, null, out var min, out var max);
            var mins = new List<double[]>();
            var maxs = new List<double[]>();
            foreach (var shape in shapes)
            {
                WriteFloats(bw, shape, target.Positions, out var mn, out var mx);
                mins.Add(mn);
                maxs.Add(mx);
            }
            bw.Flush();
            var bytes = stream.ToArray();

            var w = new JsonWriter();
            w.BeginObject();
            w.Name("asset").BeginObject().Property("version", "2.0").Property("generator", "expression-basis").EndObject();
            w.Property("scene", 0);
            w.Name("scenes").BeginArray().BeginObject().Name("nodes").BeginArray().Number(0).EndArray().EndObject().EndArray();
            w.Name("nodes").BeginArray().BeginObject().Property("name", Path.GetFileNameWithoutExtension(target.Name ?? "target")).Property("mesh", 0).EndObject().EndArray();
            w.Name("meshes").BeginArray().BeginObject();
            w.Name("primitives").BeginArray().BeginObject();
            w.Name("attributes").BeginObject().Property("POSITION", 1).EndObject();
            w.Property("indices", 0).Property("mode", 4);
            w.Name("targets").BeginArray();
            for (int s = 0; s < shapes.Count; s++) w.BeginObject().Property("POSITION", 2 + s).EndObject();
            w.EndArray();
            w.EndObject().EndArray();
            w.Name("weights").InlineArray(new double[shapes.Count]);
            w.Name("extras").BeginObject().Name("targetNames").BeginArray();
            foreach (var name in names) w.String(name);
            w.EndArray().EndObject();
            w.EndObject().EndArray();

            w.Name("buffers").BeginArray().BeginObject()
             .Property("byteLength", bytes.Length)
             .Property("uri", "data:application/octet-stream;base64," + Convert.ToBase64String(bytes))
             .EndObject().EndArray();
            w.Name("bufferViews").BeginArray();
            w.BeginObject().Property("buffer", 0).Property("byteOffset", 0).Property("byteLength", indexBytes).Property("target", 34963).EndObject();
            for (int s = 0; s <= shapes.Count; s++)
                w.BeginObject().Property("buffer", 0).Property("byteOffset", indexBytes + (long)s * positionBytes)
                 .Property("byteLength", positionBytes).Property("target", 34962).EndObject();
            w.EndArray();
            w.Name("accessors").BeginArray();
            w.BeginObject().Property("bufferView", 0).Property("componentType", 5125).Property("count", target.Triangles.Length).Property("type", "SCALAR").EndObject();
            Accessor(w, 1, n, min, max);
            for (int s = 0; s < shapes.Count; s++) Accessor(w, 2 + s, n, mins[s], maxs[s]);
            w.EndArray();
            w.EndObject();
            return w.ToString() + "\n";
        }

        static void Accessor(JsonWriter w, int view, int count, double[] min, double[] max)
        {
            w.BeginObject().Property("bufferView", view).Property("componentType", 5126).Property("count", count)
             .Property("type", "VEC3").Name("min").InlineArray(min).Name("max").InlineArray(max).EndObject();
        }

        /// <summary>Writes p − basis (or p) as floats; min/max are of the floats written, as glTF requires.</summary>
        static void WriteFloats(BinaryWriter bw, Vec3[] p, Vec3[] basis, out double[] min, out double[] max)
        {
            min = new[] { double.MaxValue, double.MaxValue, double.MaxValue };
            max = new[] { double.MinValue, double.MinValue, double.MinValue };
            for (int i = 0; i < p.Length; i++)
            {
                var v = basis == null ? p[i] : p[i] - basis[i];
                for (int c = 0; c < 3; c++)
                {
                    float f = (float)v[c];
                    bw.Write(f);
                    if (f < min[c]) min[c] = f;
                    if (f > max[c]) max[c] = f;
                }
            }
            if (p.Length == 0) { min = new double[3]; max = new double[3]; }
        }
    }
}
