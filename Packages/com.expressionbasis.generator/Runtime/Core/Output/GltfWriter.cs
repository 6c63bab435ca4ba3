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
    /// neutral mesh with one morph target per expression (position deltas), their names in
    /// mesh.extras.targetNames as Blender, three.js and glTFast read them, UVs, smooth normals and
    /// one primitive per OBJ material. glTF vertices carry one UV each, so OBJ positions are split
    /// at UV seams; every copy gets its position's delta, so the seams never open.
    /// </summary>
    public static class GltfWriter
    {
        public static string Write(ObjMesh target, IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            // One glTF vertex per distinct (position, UV) corner; triangles grouped per material.
            var split = new CornerVertices(target, splitAtNormals: false);
            var position = new List<int>(split.Position);
            var uv = split.TexCoord;
            int n = split.Count;
            bool hasUv = target.TexCoords.Length > 0 && Array.TrueForAll(uv, t => t >= 0);
            var normals = MeshAdjacency.VertexNormals(target.Positions, target.Triangles);

            var stream = new MemoryStream();
            var bw = new BinaryWriter(stream);
            var views = new List<(long offset, long length, int target)>();
            var accessors = new List<Action<JsonWriter>>();
            // Writes one buffer view and declares its accessor; returns the accessor's index.
            int View(int targetKind, Action write, Action<JsonWriter, int> accessor)
            {
                long start = stream.Position;
                write();
                bw.Flush();
                views.Add((start, stream.Position - start, targetKind));
                int view = views.Count - 1;
                accessors.Add(w => accessor(w, view));
                return accessors.Count - 1;
            }
            var primitives = new List<(int indices, int material)>();
            for (int g = 0; g < split.Groups.Count; g++)
            {
                var list = split.Groups[g];
                int accessor = View(34963, () => { foreach (var i in list) bw.Write((uint)i); },
                     (w, view) => w.BeginObject().Property("bufferView", view).Property("componentType", 5125).Property("count", list.Length).Property("type", "SCALAR").EndObject());
                primitives.Add((accessor, split.GroupMaterial[g]));
            }
            int positionAccessor = Vec3View(target.Positions, null, position, View, bw);
            int normalAccessor = Vec3View(normals, null, position, View, bw, bounds: false);
            int uvAccessor = -1;
            if (hasUv)
            {
                uvAccessor = View(34962, () =>
                {
                    foreach (var t in uv)
                    {
                        bw.Write((float)target.TexCoords[2 * t]);
                        bw.Write((float)(1 - target.TexCoords[2 * t + 1])); // glTF's v runs downwards
                    }
                }, (w, view) => w.BeginObject().Property("bufferView", view).Property("componentType", 5126).Property("count", n).Property("type", "VEC2").EndObject());
            }
            var morph = new List<int>();
            foreach (var shape in shapes) morph.Add(Vec3View(shape, target.Positions, position, View, bw));
            bw.Flush();
            var bytes = stream.ToArray();

            var json = new JsonWriter();
            json.BeginObject();
            json.Name("asset").BeginObject().Property("version", "2.0").Property("generator", "expression-basis").EndObject();
            json.Property("scene", 0);
            json.Name("scenes").BeginArray().BeginObject().Name("nodes").BeginArray().Number(0).EndArray().EndObject().EndArray();
            json.Name("nodes").BeginArray().BeginObject().Property("name", Path.GetFileNameWithoutExtension(target.Name ?? "target")).Property("mesh", 0).EndObject().EndArray();
            if (target.Materials.Length > 0)
            {
                json.Name("materials").BeginArray();
                foreach (var name in target.Materials)
                    json.BeginObject().Property("name", name).Name("pbrMetallicRoughness").BeginObject().Property("metallicFactor", 0.0).Property("roughnessFactor", 0.6).EndObject().EndObject();
                json.EndArray();
            }
            json.Name("meshes").BeginArray().BeginObject();
            json.Name("primitives").BeginArray();
            foreach (var (indexAccessor, material) in primitives)
            {
                json.BeginObject();
                json.Name("attributes").BeginObject().Property("POSITION", positionAccessor).Property("NORMAL", normalAccessor);
                if (uvAccessor >= 0) json.Property("TEXCOORD_0", uvAccessor);
                json.EndObject();
                json.Property("indices", indexAccessor).Property("mode", 4);
                if (material >= 0) json.Property("material", material);
                json.Name("targets").BeginArray();
                foreach (var a in morph) json.BeginObject().Property("POSITION", a).EndObject();
                json.EndArray();
                json.EndObject();
            }
            json.EndArray();
            json.Name("weights").InlineArray(new double[shapes.Count]);
            json.Name("extras").BeginObject().Name("targetNames").BeginArray();
            foreach (var name in names) json.String(name);
            json.EndArray().EndObject();
            json.EndObject().EndArray();
            json.Name("buffers").BeginArray().BeginObject()
                .Property("byteLength", bytes.Length)
                .Property("uri", "data:application/octet-stream;base64," + Convert.ToBase64String(bytes))
                .EndObject().EndArray();
            json.Name("bufferViews").BeginArray();
            foreach (var (offset, length, kind) in views)
                json.BeginObject().Property("buffer", 0).Property("byteOffset", offset).Property("byteLength", length).Property("target", kind).EndObject();
            json.EndArray();
            json.Name("accessors").BeginArray();
            foreach (var a in accessors) a(json);
            json.EndArray();
            json.EndObject();
            return json.ToString() + "\n";
        }

        /// <summary>Writes p − basis (or p) per glTF vertex as floats with the min/max glTF wants
        /// for positions and morph targets; returns the accessor's index.</summary>
        static int Vec3View(Vec3[] p, Vec3[] basis, List<int> position, Func<int, Action, Action<JsonWriter, int>, int> view, BinaryWriter bw, bool bounds = true)
        {
            var min = new[] { double.MaxValue, double.MaxValue, double.MaxValue };
            var max = new[] { double.MinValue, double.MinValue, double.MinValue };
            return view(34962, () =>
            {
                foreach (int i in position)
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
                if (position.Count == 0) { min = new double[3]; max = new double[3]; }
            }, (w, v) =>
            {
                w.BeginObject().Property("bufferView", v).Property("componentType", 5126).Property("count", position.Count).Property("type", "VEC3");
                if (bounds) w.Name("min").InlineArray(min).Name("max").InlineArray(max);
                w.EndObject();
            });
        }
    }
}
