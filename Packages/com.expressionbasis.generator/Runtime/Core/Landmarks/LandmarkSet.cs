using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Json;

namespace ExpressionBasis.Landmarks
{
    /// <summary>One named source vertex of a template ("eye_outer_R"), 0-based in the order of the OBJ's `v` lines.</summary>
    public readonly struct Landmark
    {
        public readonly string Name;
        public readonly int Vertex;

        public Landmark(string name, int vertex) { Name = name; Vertex = vertex; }
    }

    /// <summary>
    /// A template's landmarks, and their versioned file format:
    /// {"format": "expression-basis-landmarks", "version": 1, "landmarks": [{"name": "eye_outer_R", "vertex": 123}, …]}.
    /// Once per template: <c>suggest-markers</c> proposes each landmark's vertex on every new target.
    /// Bad files are <see cref="MarkerException"/>s (file, line, entry), as marker files are.
    /// </summary>
    public sealed class LandmarkSet
    {
        public const string Format = "expression-basis-landmarks";
        public const int Version = 1;

        public List<Landmark> Landmarks { get; } = new List<Landmark>();

        public LandmarkSet() { }
        public LandmarkSet(IEnumerable<Landmark> landmarks) { Landmarks.AddRange(landmarks); }

        public static LandmarkSet Read(string path)
        {
            string text;
            try { text = File.ReadAllText(path); }
            catch (IOException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            catch (UnauthorizedAccessException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            return Parse(text, path);
        }

        public static LandmarkSet Parse(string text, string file)
        {
            object root;
            Dictionary<object, int> lines;
            try { root = JsonReader.Parse(text, out lines); }
            catch (JsonException e) { throw new MarkerException(file, e.Line, "not valid JSON: " + e.Message); }
            if (!(root is Dictionary<string, object> o))
                throw new MarkerException(file, 1, "expected a JSON object with \"format\", \"version\" and \"landmarks\"");
            if (!o.TryGetValue("format", out var format) || !(format is string f) || f != Format)
                throw new MarkerException(file, lines[o], $"\"format\" must be \"{Format}\"");
            if (!o.TryGetValue("version", out var version) || !(version is double v))
                throw new MarkerException(file, lines[o], "\"version\" is missing");
            if (v != Version)
                throw new MarkerException(file, lines[o], $"version {v.ToString(CultureInfo.InvariantCulture)} is not supported (this build reads version {Version})");
            if (!o.TryGetValue("landmarks", out var items) || !(items is List<object> list))
                throw new MarkerException(file, lines[o], "\"landmarks\" must be an array");
            var set = new LandmarkSet();
            var names = new Dictionary<string, int>(StringComparer.Ordinal);
            var vertices = new Dictionary<int, int>();
            for (int i = 0; i < list.Count; i++)
            {
                if (!(list[i] is Dictionary<string, object> p))
                    throw new MarkerException(file, lines[list], $"landmark {i + 1} is not an object {{\"name\": …, \"vertex\": …}}");
                int line = lines[p];
                if (!p.TryGetValue("name", out var n) || !(n is string name) || name.Length == 0)
                    throw new MarkerException(file, line, $"landmark {i + 1}: \"name\" must be a non-empty string");
                if (!p.TryGetValue("vertex", out var value) || !(value is double d))
                    throw new MarkerException(file, line, $"landmark {i + 1} (\"{name}\"): \"vertex\" must be a vertex index");
                if (d != Math.Floor(d) || d < 0 || d > int.MaxValue)
                    throw new MarkerException(file, line, $"landmark {i + 1} (\"{name}\"): \"vertex\" is {d.ToString(CultureInfo.InvariantCulture)}, not a 0-based vertex index");
                if (names.TryGetValue(name, out int j))
                    throw new MarkerException(file, line, $"landmark {i + 1}: the name \"{name}\" is already used by landmark {j + 1}");
                if (vertices.TryGetValue((int)d, out int k))
                    throw new MarkerException(file, line, $"landmark {i + 1} (\"{name}\"): vertex {(int)d} is already landmark {k + 1}");
                names[name] = i;
                vertices[(int)d] = i;
                set.Landmarks.Add(new Landmark(name, (int)d));
            }
            return set;
        }

        /// <summary>Every landmark's vertex within the template's <paramref name="vertexCount"/>, or a message naming the first that is not.</summary>
        public void Validate(int vertexCount, string file)
        {
            for (int i = 0; i < Landmarks.Count; i++)
                if (Landmarks[i].Vertex >= vertexCount)
                    throw new MarkerException(file, 0, $"landmark {i + 1} (\"{Landmarks[i].Name}\"): vertex {Landmarks[i].Vertex} is out of range (the template has {vertexCount} vertices, 0–{vertexCount - 1})");
            if (Landmarks.Count < 3)
                throw new MarkerException(file, 0, $"{Landmarks.Count} landmark(s): at least 3 are needed");
        }

        public string ToJson()
        {
            var w = new JsonWriter();
            w.BeginObject().Property("format", Format).Property("version", Version).Name("landmarks").BeginArray();
            foreach (var l in Landmarks) w.BeginObject().Property("name", l.Name).Property("vertex", l.Vertex).EndObject();
            w.EndArray().EndObject();
            return w.ToString() + "\n";
        }

        /// <summary>Index of each landmark's left/right counterpart by name (the token "L" and "R"
        /// swapped: "eye_outer_R" ↔ "eye_outer_L"), −1 for a landmark without one (midline points).</summary>
        public int[] Counterparts()
        {
            var byName = new Dictionary<string, int>(StringComparer.Ordinal);
            for (int i = 0; i < Landmarks.Count; i++) byName[Landmarks[i].Name] = i;
            var result = new int[Landmarks.Count];
            for (int i = 0; i < result.Length; i++)
            {
                var tokens = Landmarks[i].Name.Split('_');
                bool sided = false;
                for (int k = 0; k < tokens.Length; k++)
                {
                    if (tokens[k] == "L") { tokens[k] = "R"; sided = true; }
                    else if (tokens[k] == "R") { tokens[k] = "L"; sided = true; }
                }
                result[i] = sided && byName.TryGetValue(string.Join("_", tokens), out int j) ? j : -1;
            }
            return result;
        }
    }
}
