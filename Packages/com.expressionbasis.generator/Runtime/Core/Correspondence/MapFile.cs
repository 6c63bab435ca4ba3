using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Saves and loads a <see cref="MeshCorrespondence"/> (`expression-basis correspond --out map.json`),
    /// so the correspondence is computed once per character pair. Versioned:
    /// {"format": "expression-basis-map", "version": 1, "source": {...}, "target": {...},
    ///  "alignment": {...}, "pairs": {"source": [...], "target": [...]}, "vertices": {...}, "rounds": [...]}.
    /// The meshes' fingerprints are checked on load, so a map is never applied to other meshes.
    /// </summary>
    public static class MapFile
    {
        public const string Format = "expression-basis-map";
        public const int Version = 1;

        public static string ToJson(MeshCorrespondence c)
        {
            var w = new JsonWriter();
            w.BeginObject().Property("format", Format).Property("version", Version);
            Fingerprint(w, "source", c.Source);
            Fingerprint(w, "target", c.Target);
            var a = c.Alignment;
            var r = a.Rotation;
            w.Name("alignment").BeginObject().Property("scale", a.Scale)
             .Name("rotation").InlineArray(new[] { r.M00, r.M01, r.M02, r.M10, r.M11, r.M12, r.M20, r.M21, r.M22 })
             .Name("translation").InlineArray(new[] { a.Translation.X, a.Translation.Y, a.Translation.Z })
             .EndObject();
            w.Property("propagatedTriangles", c.PropagatedTriangles);
            w.Name("pairs").BeginObject()
             .Name("source").InlineArray(ToDoubles(c.Map.Source))
             .Name("target").InlineArray(ToDoubles(c.Map.Target))
             .EndObject();
            w.Name("vertices").BeginObject()
             .Name("start").InlineArray(ToDoubles(c.Vertices.Start))
             .Name("source").InlineArray(ToDoubles(c.Vertices.SourceVertex))
             .Name("weight").InlineArray(c.Vertices.Weight)
             .EndObject();
            var flat = new double[3 * c.DeformedSource.Length];
            for (int i = 0; i < c.DeformedSource.Length; i++)
            {
                flat[3 * i] = c.DeformedSource[i].X;
                flat[3 * i + 1] = c.DeformedSource[i].Y;
                flat[3 * i + 2] = c.DeformedSource[i].Z;
            }
            w.Name("deformedSource").InlineArray(flat);
            w.Name("rounds").BeginArray();
            foreach (var round in c.Rounds) Round(w, round);
            w.EndArray();
            w.EndObject();
            return w.ToString() + "\n";
        }

        public static void Round(JsonWriter w, CorrespondenceRound round)
        {
            w.BeginObject()
             .Property("closestPointWeight", round.ClosestPointWeight)
             .Property("energy", round.Energy)
             .Property("smoothness", round.Smoothness)
             .Property("identity", round.Identity)
             .Property("closestPoint", round.ClosestPoint)
             .Property("closestPoints", round.ClosestPointCount)
             .Property("meanDistance", round.MeanDistance)
             .Property("maxDistance", round.MaxDistance)
             .Property("seconds", round.Seconds)
             .EndObject();
        }

        static void Fingerprint(JsonWriter w, string name, MeshFingerprint f) =>
            w.Name(name).BeginObject().Property("vertices", f.Vertices).Property("triangles", f.Triangles).Property("topologyHash", f.HashHex).EndObject();

        static double[] ToDoubles(int[] a)
        {
            var d = new double[a.Length];
            for (int i = 0; i < a.Length; i++) d[i] = a[i];
            return d;
        }

        /// <summary>Loads a map and checks it was made for these meshes.</summary>
        public static MeshCorrespondence Read(string path, MeshFingerprint source, MeshFingerprint target)
        {
            string text;
            try { text = File.ReadAllText(path); }
            catch (IOException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            object root;
            Dictionary<object, int> lines;
            try { root = JsonReader.Parse(text, out lines); }
            catch (JsonException e) { throw new MarkerException(path, e.Line, "not valid JSON: " + e.Message); }
            try
            {
                var o = (Dictionary<string, object>)root;
                if (!(o.TryGetValue("format", out var f) && f as string == Format))
                    throw new MarkerException(path, 1, $"\"format\" must be \"{Format}\" (is this a marker file? use --markers for those)");
                if (!(o["version"] is double v) || v != Version)
                    throw new MarkerException(path, 1, $"map version {o["version"]} is not supported (this build reads version {Version})");
                var s = ReadFingerprint(o, "source");
                var t = ReadFingerprint(o, "target");
                if (!s.Equals(source))
                    throw new MarkerException(path, 0, $"was made for a source of {s.Vertices} vertices and {s.Triangles} triangles (topology {s.HashHex}); this source has {source.Vertices} and {source.Triangles} ({source.HashHex})");
                if (!t.Equals(target))
                    throw new MarkerException(path, 0, $"was made for a target of {t.Vertices} vertices and {t.Triangles} triangles (topology {t.HashHex}); this target has {target.Vertices} and {target.Triangles} ({target.HashHex})");
                var a = (Dictionary<string, object>)o["alignment"];
                var r = Doubles(a["rotation"]);
                var tr = Doubles(a["translation"]);
                var alignment = new SimilarityTransform((double)a["scale"], new Mat3(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]), new Vec3(tr[0], tr[1], tr[2]));
                var pairs = (Dictionary<string, object>)o["pairs"];
                var map = new TriangleMap(Ints(pairs["source"]), Ints(pairs["target"]), null, source.Triangles, target.Triangles);
                var vertices = (Dictionary<string, object>)o["vertices"];
                var start = Ints(vertices["start"]);
                var sv = Ints(vertices["source"]);
                var weight = Doubles(vertices["weight"]);
                if (start.Length != target.Vertices + 1 || sv.Length != weight.Length || start[start.Length - 1] != sv.Length)
                    throw new MarkerException(path, 0, "\"vertices\" does not match the target's vertex count");
                foreach (int i in sv)
                    if ((uint)i >= (uint)source.Vertices) throw new MarkerException(path, 0, $"\"vertices\" names source vertex {i}, out of range");
                var flat = Doubles(o["deformedSource"]);
                if (flat.Length != 3 * source.Vertices) throw new MarkerException(path, 0, "\"deformedSource\" does not match the source's vertex count");
                var deformed = new Vec3[source.Vertices];
                for (int i = 0; i < deformed.Length; i++) deformed[i] = new Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
                var c = new MeshCorrespondence
                {
                    DeformedSource = deformed,
                    Alignment = alignment,
                    Map = map,
                    Vertices = new VertexCorrespondence(start, sv, weight),
                    Source = s,
                    Target = t,
                    PropagatedTriangles = o.TryGetValue("propagatedTriangles", out var pt) && pt is double p ? (int)p : 0,
                };
                return c;
            }
            catch (Exception e) when (e is KeyNotFoundException || e is InvalidCastException || e is NullReferenceException || e is ArgumentException || e is IndexOutOfRangeException)
            {
                throw new MarkerException(path, 0, "is not a complete expression-basis map: " + e.Message);
            }
        }

        static MeshFingerprint ReadFingerprint(Dictionary<string, object> o, string key)
        {
            var f = (Dictionary<string, object>)o[key];
            return new MeshFingerprint((int)(double)f["vertices"], (int)(double)f["triangles"],
                                       ulong.Parse((string)f["topologyHash"], NumberStyles.HexNumber, CultureInfo.InvariantCulture));
        }

        static double[] Doubles(object o)
        {
            var list = (List<object>)o;
            var d = new double[list.Count];
            for (int i = 0; i < d.Length; i++) d[i] = (double)list[i];
            return d;
        }

        static int[] Ints(object o)
        {
            var list = (List<object>)o;
            var d = new int[list.Count];
            for (int i = 0; i < d.Length; i++)
            {
                double v = (double)list[i];
                if (v != Math.Floor(v) || v < 0 || v > int.MaxValue) throw new ArgumentException($"{v} is not an index");
                d[i] = (int)v;
            }
            return d;
        }
    }
}
