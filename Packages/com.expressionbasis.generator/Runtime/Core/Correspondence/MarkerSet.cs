using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Json;

namespace ExpressionBasis.Correspondence
{
    /// <summary>One marker: a source vertex and the target vertex it corresponds to, 0-based in
    /// the order of each OBJ's `v` lines, optionally named ("nose tip").</summary>
    public readonly struct MarkerPair
    {
        public readonly int Source;
        public readonly int Target;
        public readonly string Name;
        /// <summary>How sure a suggested marker is, 0–1 (<c>suggest-markers</c>); null for a marker placed by hand.</summary>
        public readonly double? Confidence;

        public MarkerPair(int source, int target, string name = null, double? confidence = null)
        {
            Source = source;
            Target = target;
            Name = name;
            Confidence = confidence;
        }
    }

    /// <summary>
    /// Correspondence markers, and their versioned file format (a contract other tools rely on):
    /// {"format": "expression-basis-markers", "version": 1, "pairs": [{"source": 123, "target": 456, "name": "…", "confidence": 0.9}, …]}
    /// ("name" and "confidence" optional; a reader ignores keys it does not know, so older readers take suggested files).
    /// Engine-free: Unity's CorrespondenceMarkers asset holds the same data.
    /// </summary>
    public sealed class MarkerSet
    {
        public const string Format = "expression-basis-markers";
        public const int Version = 1;

        public List<MarkerPair> Pairs { get; } = new List<MarkerPair>();

        public MarkerSet() { }
        public MarkerSet(IEnumerable<MarkerPair> pairs) { Pairs.AddRange(pairs); }

        public static MarkerSet Read(string path)
        {
            string text;
            try { text = File.ReadAllText(path); }
            catch (IOException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            catch (UnauthorizedAccessException e) { throw new MarkerException(path, 0, "cannot be read: " + e.Message); }
            return Parse(text, path);
        }

        public static MarkerSet Parse(string text, string name)
        {
            object root;
            Dictionary<object, int> lines;
            try { root = JsonReader.Parse(text, out lines); }
            catch (JsonException e) { throw new MarkerException(name, e.Line, "not valid JSON: " + e.Message); }
            if (!(root is Dictionary<string, object> o))
                throw new MarkerException(name, 1, "expected a JSON object with \"format\", \"version\" and \"pairs\"");
            if (!o.TryGetValue("format", out var format) || !(format is string f) || f != Format)
                throw new MarkerException(name, lines[o], $"\"format\" must be \"{Format}\"");
            if (!o.TryGetValue("version", out var version) || !(version is double v))
                throw new MarkerException(name, lines[o], "\"version\" is missing");
            if (v != Version)
                throw new MarkerException(name, lines[o], $"version {v.ToString(CultureInfo.InvariantCulture)} is not supported (this build reads version {Version})");
            if (!o.TryGetValue("pairs", out var pairs) || !(pairs is List<object> list))
                throw new MarkerException(name, lines[o], "\"pairs\" must be an array");
            var set = new MarkerSet();
            for (int i = 0; i < list.Count; i++)
            {
                if (!(list[i] is Dictionary<string, object> p))
                    throw new MarkerException(name, lines[list], $"pair {i + 1} is not an object {{\"source\": …, \"target\": …}}");
                int line = lines[p];
                int s = Index(p, "source", name, line, i);
                int t = Index(p, "target", name, line, i);
                string label = null;
                if (p.TryGetValue("name", out var n) && n != null)
                {
                    label = n as string;
                    if (label == null) throw new MarkerException(name, line, $"pair {i + 1}: \"name\" must be a string");
                }
                double? confidence = null;
                if (p.TryGetValue("confidence", out var c) && c != null)
                {
                    if (!(c is double cd) || !(cd >= 0 && cd <= 1))
                        throw new MarkerException(name, line, $"pair {i + 1}: \"confidence\" must be a number from 0 to 1");
                    confidence = cd;
                }
                set.Pairs.Add(new MarkerPair(s, t, label, confidence));
            }
            return set;
        }

        static int Index(Dictionary<string, object> p, string key, string file, int line, int i)
        {
            if (!p.TryGetValue(key, out var value) || !(value is double d))
                throw new MarkerException(file, line, $"pair {i + 1}: \"{key}\" must be a vertex index");
            if (d != Math.Floor(d) || d < 0 || d > int.MaxValue)
                throw new MarkerException(file, line, $"pair {i + 1}: \"{key}\" is {d.ToString(CultureInfo.InvariantCulture)}, not a 0-based vertex index");
            return (int)d;
        }

        public string ToJson()
        {
            var w = new JsonWriter();
            w.BeginObject().Property("format", Format).Property("version", Version).Name("pairs").BeginArray();
            foreach (var p in Pairs)
            {
                w.BeginObject().Property("source", p.Source).Property("target", p.Target);
                if (p.Name != null) w.Property("name", p.Name);
                if (p.Confidence.HasValue) w.Property("confidence", Math.Round(p.Confidence.Value, 4));
                w.EndObject();
            }
            w.EndArray().EndObject();
            return w.ToString() + "\n";
        }

        /// <summary>
        /// Checks every index against both meshes and reports duplicates, by pair number (1-based,
        /// as a person counts them in the file). Returns every problem, not just the first.
        /// </summary>
        public List<string> Validate(int sourceVertexCount, int targetVertexCount)
        {
            var problems = new List<string>();
            var bySource = new Dictionary<int, int>();
            var byTarget = new Dictionary<int, int>();
            for (int i = 0; i < Pairs.Count; i++)
            {
                var p = Pairs[i];
                string label = p.Name != null ? $"pair {i + 1} (\"{Excerpt.Of(p.Name)}\")" : $"pair {i + 1}";
                if (p.Source < 0 || p.Source >= sourceVertexCount)
                    problems.Add($"{label}: source vertex {p.Source} is out of range (the source has {sourceVertexCount} vertices, 0–{sourceVertexCount - 1})");
                if (p.Target < 0 || p.Target >= targetVertexCount)
                    problems.Add($"{label}: target vertex {p.Target} is out of range (the target has {targetVertexCount} vertices, 0–{targetVertexCount - 1})");
                if (bySource.TryGetValue(p.Source, out int j))
                    problems.Add($"{label}: source vertex {p.Source} is already used by pair {j + 1}");
                else bySource[p.Source] = i;
                if (byTarget.TryGetValue(p.Target, out int k))
                    problems.Add($"{label}: target vertex {p.Target} is already used by pair {k + 1}");
                else byTarget[p.Target] = i;
            }
            return problems;
        }
    }

    /// <summary>A bad marker file or marker set: names the file, the line (0 when unknown) and the pair.</summary>
    public sealed class MarkerException : Exception
    {
        public string File { get; }
        public int Line { get; }

        public MarkerException(string file, int line, string problem)
            : base(line > 0 ? $"{file}:{line}: {problem}" : $"{file}: {problem}")
        {
            File = file;
            Line = line;
        }
    }
}
