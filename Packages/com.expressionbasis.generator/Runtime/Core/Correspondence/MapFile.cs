using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Saves and loads a <see cref="MeshCorrespondence"/> (`expression-basis correspond --out map.json`),
    /// so the correspondence is computed once per character pair. Versioned:
    /// {"format": "expression-basis-map", "version": 1, "source": {...}, "target": {...},
    ///  "alignment": {...}, "pairs": {"source": [...], "target": [...], "weight": [...]}, "vertices": {...}, "rounds": [...]}.
    /// "pairs.weight" is there only when some pair weighs less than 1 (the rings at the border of
    /// the template's reach, <see cref="TriangleMapBuilder"/>); without it every pair weighs 1.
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
            Alignment(w.Name("alignment"), c.Alignment);
            w.Property("propagatedTriangles", c.PropagatedTriangles);
            w.Name("pairs").BeginObject()
             .Name("source").InlineArray(ToDoubles(c.Map.Source))
             .Name("target").InlineArray(ToDoubles(c.Map.Target));
            if (Array.Exists(c.Map.Weight, x => x != 1)) w.Name("weight").InlineArray(c.Map.Weight);
            w.EndObject();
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

        /// <summary>A similarity as JSON, the same in maps and reports: scale, rotation (row-major,
        /// and as axis and degrees for people), translation, and the fit's RMS residual.</summary>
        public static void Alignment(JsonWriter w, SimilarityTransform a)
        {
            var r = a.Rotation;
            var (degrees, axis) = a.AxisAngle();
            w.BeginObject()
             .Property("scale", a.Scale)
             .Property("rotationDegrees", degrees)
             .Name("rotationAxis").InlineArray(new[] { axis.X, axis.Y, axis.Z })
             .Name("rotation").InlineArray(new[] { r.M00, r.M01, r.M02, r.M10, r.M11, r.M12, r.M20, r.M21, r.M22 })
             .Name("translation").InlineArray(new[] { a.Translation.X, a.Translation.Y, a.Translation.Z })
             .Property("rmsError", a.RmsError)
             .EndObject();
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
            catch (UnauthorizedAccessException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            object root;
            Dictionary<object, int> lines;
            try { root = JsonReader.Parse(text, out lines); }
            catch (JsonException e) { throw new MarkerException(path, e.Line, "not valid JSON: " + e.Message); }
            var r = new Fields(path, lines);
            var o = r.Object(root, "the file");
            if (!(o.TryGetValue("format", out var f) && f as string == Format))
                throw new MarkerException(path, r.LineOf(o), $"\"format\" must be \"{Format}\" (is this a marker file? use --markers for those)");
            double version = r.Number(o, "version");
            if (version != Version) throw new MarkerException(path, r.LineOf(o), $"map version {version.ToString(CultureInfo.InvariantCulture)} is not supported (this build reads version {Version})");
            var s = r.Fingerprint(o, "source");
            var t = r.Fingerprint(o, "target");
            if (!s.Equals(source))
                throw new MarkerException(path, 0, $"was made for a source of {s.Vertices} vertices and {s.Triangles} triangles (topology {s.HashHex}); this source has {source.Vertices} and {source.Triangles} ({source.HashHex})");
            if (!t.Equals(target))
                throw new MarkerException(path, 0, $"was made for a target of {t.Vertices} vertices and {t.Triangles} triangles (topology {t.HashHex}); this target has {target.Vertices} and {target.Triangles} ({target.HashHex})");
            var a = r.Object(r.Field(o, "alignment"), "\"alignment\"");
            var rot = r.Numbers(a, "rotation", 9, "alignment");
            var tr = r.Numbers(a, "translation", 3, "alignment");
            double scale = r.Number(a, "scale");
            // A similarity p ↦ s R p + t as the fit makes it: s positive (and its inverse finite),
            // R a rotation, t a coordinate. A tampered map (R of nine zeros, or of 1e300) was taken
            // and gave outputs half a unit off, or a failure that named no file (issue 7).
            if (!(scale > 0) || double.IsInfinity(scale) || double.IsInfinity(1 / scale))
                throw new MarkerException(path, r.LineOf(a), $"\"alignment.scale\" is {Describe(scale)}: it must be positive and finite");
            var rotation = new Mat3(rot[0], rot[1], rot[2], rot[3], rot[4], rot[5], rot[6], rot[7], rot[8]);
            CheckRotation(path, r.LineOf(a["rotation"]), rotation);
            foreach (var x in tr)
                if (!(Math.Abs(x) <= CoordinateRange.MaxMagnitude))
                    throw new MarkerException(path, r.LineOf(a["translation"]), $"\"alignment.translation\" has {Describe(x)}: beyond ±1e100, more than the solve can carry");
            var alignment = new SimilarityTransform(scale, rotation, new Vec3(tr[0], tr[1], tr[2]));
            var pairs = r.Object(r.Field(o, "pairs"), "\"pairs\"");
            var ps = r.Indices(pairs, "source", source.Triangles, "pairs");
            var pt = r.Indices(pairs, "target", target.Triangles, "pairs");
            if (ps.Length != pt.Length) throw new MarkerException(path, r.LineOf(pairs), "\"pairs.source\" and \"pairs.target\" differ in length");
            if (ps.Length == 0) throw new MarkerException(path, r.LineOf(pairs), "\"pairs\" is empty: the map pairs no triangles, so no expression could reach the target");
            double[] pw = null;
            if (pairs.ContainsKey("weight"))
            {
                pw = r.Numbers(pairs, "weight", ps.Length);
                for (int i = 0; i < pw.Length; i++)
                    if (!(pw[i] >= 0 && pw[i] <= 1)) throw new MarkerException(path, r.LineOf(pairs), $"\"pairs.weight\"[{i}] is {pw[i].ToString(CultureInfo.InvariantCulture)}: a pair's weight is in [0, 1]");
            }
            var vertices = r.Object(r.Field(o, "vertices"), "\"vertices\"");
            var start = r.Indices(vertices, "start", int.MaxValue, "vertices");
            var sv = r.Indices(vertices, "source", source.Vertices, "vertices");
            var weight = r.Numbers(vertices, "weight", sv.Length, "vertices");
            if (start.Length != target.Vertices + 1 || start[0] != 0 || start[start.Length - 1] != sv.Length)
                throw new MarkerException(path, r.LineOf(vertices), "\"vertices.start\" does not match the target's vertex count");
            for (int v = 0; v < target.Vertices; v++)
            {
                if (start[v + 1] < start[v]) throw new MarkerException(path, r.LineOf(vertices), "\"vertices.start\" must not decrease");
                double sum = 0;
                for (int e = start[v]; e < start[v + 1]; e++)
                {
                    if (!(weight[e] >= -1e-9 && weight[e] <= 1 + 1e-9)) throw new MarkerException(path, r.LineOf(vertices), $"\"vertices.weight\" {weight[e].ToString(CultureInfo.InvariantCulture)} of target vertex {v} is not a barycentric weight in [0, 1]");
                    sum += weight[e];
                }
                if (start[v + 1] > start[v] && Math.Abs(sum - 1) > 1e-6) throw new MarkerException(path, r.LineOf(vertices), $"the weights of target vertex {v} sum to {sum.ToString(CultureInfo.InvariantCulture)}, not 1");
            }
            var flat = r.Numbers(o, "deformedSource", 3 * source.Vertices);
            for (int i = 0; i < flat.Length; i++)
                if (!(Math.Abs(flat[i]) <= CoordinateRange.MaxMagnitude))
                    throw new MarkerException(path, r.LineOf(o["deformedSource"]), $"\"deformedSource\"[{i}] is {Describe(flat[i])}: beyond ±1e100, more than the solve can carry");
            var deformed = new Vec3[source.Vertices];
            for (int i = 0; i < deformed.Length; i++) deformed[i] = new Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
            return new MeshCorrespondence
            {
                Alignment = alignment,
                Map = new TriangleMap(ps, pt, pw, source.Triangles, target.Triangles),
                Vertices = new VertexCorrespondence(start, sv, weight),
                Source = s,
                Target = t,
                DeformedSource = deformed,
                PropagatedTriangles = o.TryGetValue("propagatedTriangles", out var prop) && prop is double d ? (int)d : 0,
            };
        }

        /// <summary>‖RᵀR − I‖ (Frobenius) at most this: a rotation written by the fit and read back
        /// is orthonormal to about 1e-15; relative, as R's entries are of order 1.</summary>
        public const double RotationTolerance = 1e-6;

        /// <summary>Refuses a rotation that is not one: RᵀR = I within <see cref="RotationTolerance"/>
        /// and det R = +1 (−1 would mirror the source).</summary>
        static void CheckRotation(string path, int line, Mat3 r)
        {
            var error = r.Transpose() * r - Mat3.Identity;
            double off = Math.Sqrt(error.FrobeniusSquared);
            if (!(off <= RotationTolerance))
                throw new MarkerException(path, line, $"\"alignment.rotation\" is not a rotation: ‖RᵀR − I‖ = {Describe(off)} (at most {RotationTolerance.ToString("R", CultureInfo.InvariantCulture)} for an orthonormal matrix); the map was changed after it was written");
            double det = r.Determinant;
            if (!(det > 0))
                throw new MarkerException(path, line, $"\"alignment.rotation\" has determinant {Describe(det)}: a reflection, not a rotation; the map was changed after it was written");
        }

        static string Describe(double d) => d.ToString("G6", CultureInfo.InvariantCulture);

        /// <summary>Typed access to the parsed JSON, each failure naming the field and its line.</summary>
        sealed class Fields
        {
            readonly string _path;
            readonly Dictionary<object, int> _lines;

            public Fields(string path, Dictionary<object, int> lines) { _path = path; _lines = lines; }

            public int LineOf(object o) => o != null && _lines.TryGetValue(o, out int l) ? l : 0;

            public object Field(Dictionary<string, object> o, string key)
            {
                if (!o.TryGetValue(key, out var v)) throw new MarkerException(_path, LineOf(o), $"\"{key}\" is missing: not a complete expression-basis map");
                return v;
            }

            public Dictionary<string, object> Object(object v, string what) =>
                v as Dictionary<string, object> ?? throw new MarkerException(_path, LineOf(v), $"{what} must be a JSON object");

            public double Number(Dictionary<string, object> o, string key) =>
                Field(o, key) is double d && !double.IsNaN(d) ? d : throw new MarkerException(_path, LineOf(o), $"\"{key}\" must be a number");

            /// <summary>An array of <paramref name="count"/> numbers; <paramref name="parent"/> (the
            /// object that holds it, "vertices") helps name it in messages.</summary>
            public double[] Numbers(Dictionary<string, object> o, string key, int count, string parent = null)
            {
                var list = Field(o, key) as List<object> ?? throw new MarkerException(_path, LineOf(o), $"{Name(key, parent)} must be an array of numbers");
                if (list.Count != count) throw new MarkerException(_path, LineOf(list), $"{Name(key, parent)} has {list.Count} numbers; {count} were expected");
                var d = new double[count];
                for (int i = 0; i < count; i++)
                    d[i] = list[i] is double x ? x : throw new MarkerException(_path, LineOf(list), $"{Name(key, parent, i)} is {Describe(list[i])}: not a number");
                return d;
            }

            public int[] Indices(Dictionary<string, object> o, string key, int limit, string parent = null)
            {
                var list = Field(o, key) as List<object> ?? throw new MarkerException(_path, LineOf(o), $"{Name(key, parent)} must be an array of indices");
                var d = new int[list.Count];
                for (int i = 0; i < d.Length; i++)
                {
                    if (!(list[i] is double x) || x != Math.Floor(x) || x < 0 || x >= limit)
                        throw new MarkerException(_path, LineOf(list), $"{Name(key, parent, i)} is {Describe(list[i])}: not an index below {limit}");
                    d[i] = (int)x;
                }
                return d;
            }

            /// <summary>"weight" in "vertices", "source"[3] in "pairs".</summary>
            static string Name(string key, string parent, int index = -1) =>
                $"\"{key}\"" + (index >= 0 ? $"[{index}]" : "") + (parent != null ? $" in \"{parent}\"" : "");

            /// <summary>A JSON value as a message quotes it: strings shortened (<see cref="Excerpt"/>),
            /// arrays and objects by kind, never their contents.</summary>
            static string Describe(object v) => v switch
            {
                null => "null",
                double d => Excerpt.Of(d.ToString("R", CultureInfo.InvariantCulture)),
                string s => "\"" + Excerpt.Of(s) + "\"",
                bool b => b ? "true" : "false",
                List<object> _ => "an array",
                _ => "an object",
            };

            public MeshFingerprint Fingerprint(Dictionary<string, object> o, string key)
            {
                var f = Object(Field(o, key), $"\"{key}\"");
                var hash = Field(f, "topologyHash") as string;
                if (hash == null || !ulong.TryParse(hash, NumberStyles.HexNumber, CultureInfo.InvariantCulture, out ulong h))
                    throw new MarkerException(_path, LineOf(f), $"\"{key}.topologyHash\" must be a hexadecimal string");
                double vertices = Number(f, "vertices"), triangles = Number(f, "triangles");
                if (vertices < 0 || triangles < 0 || vertices > int.MaxValue || triangles > int.MaxValue)
                    throw new MarkerException(_path, LineOf(f), $"\"{key}\" has impossible counts");
                return new MeshFingerprint((int)vertices, (int)triangles, h);
            }
        }
    }
}
