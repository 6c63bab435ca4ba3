using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using ExpressionBasis.Json;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// The command line's marker file: {"format": "expression-basis-markers", "version": 1,
    /// "pairs": [{"source": 123, "target": 456, "name": "..."}]}. The core has a JSON writer but
    /// no reader yet, so this reads the small subset the format uses; errors name the file and
    /// the line, as the OBJ reader's do.
    /// </summary>
    public static class MarkerJson
    {
        public const string Format = "expression-basis-markers";
        public const int Version = 1;

        public static string Write(IReadOnlyList<MarkerPair> pairs)
        {
            var w = new JsonWriter();
            w.BeginObject().Property("format", Format).Property("version", (long)Version);
            w.Name("pairs").BeginArray();
            foreach (var p in pairs)
            {
                w.BeginObject().Property("source", (long)p.Source).Property("target", (long)p.Target);
                if (p.Name != null) w.Property("name", p.Name);
                w.EndObject();
            }
            w.EndArray().EndObject();
            return w.ToString() + "\n";
        }

        public static List<MarkerPair> Read(string text, string file)
        {
            var parser = new JsonSubset(text, file);
            var root = parser.ParseDocument() as Dictionary<string, object>;
            if (root == null) throw parser.Error(1, "the marker file must be a JSON object");
            if (!(root.TryGetValue("format", out var format) && format as string == Format))
                throw parser.Error(1, $"not a marker file: \"format\" must be \"{Format}\"");
            if (!root.TryGetValue("version", out var version) || !(version is double v) || v != Version)
                throw parser.Error(1, $"unsupported marker file version (this reader knows version {Version})");
            if (!root.TryGetValue("pairs", out var list) || !(list is List<object> items))
                throw parser.Error(1, "\"pairs\" must be an array");
            var pairs = new List<MarkerPair>();
            for (int i = 0; i < items.Count; i++)
            {
                int line = parser.LineOf(items[i]);
                if (!(items[i] is Dictionary<string, object> o)) throw parser.Error(line, $"pair {i + 1} must be an object");
                int source = Index(o, "source", i, line, parser);
                int target = Index(o, "target", i, line, parser);
                o.TryGetValue("name", out var name);
                if (name != null && !(name is string)) throw parser.Error(line, $"pair {i + 1}: \"name\" must be a string");
                pairs.Add(new MarkerPair(source, target, name as string));
            }
            return pairs;
        }

        static int Index(Dictionary<string, object> o, string key, int i, int line, JsonSubset parser)
        {
            if (!o.TryGetValue(key, out var x) || !(x is double d) || d != Math.Floor(d) || d < 0 || d > int.MaxValue)
                throw parser.Error(line, $"pair {i + 1}: \"{key}\" must be a vertex index (a whole number ≥ 0)");
            return (int)d;
        }
    }

    /// <summary>Objects, arrays, strings, numbers, true/false/null: enough for marker files.
    /// Remembers each object's line for messages.</summary>
    sealed class JsonSubset
    {
        readonly string _s;
        readonly string _file;
        int _i;
        int _line = 1;
        readonly Dictionary<object, int> _lines = new Dictionary<object, int>(new SameObject());

        // netstandard2.1 has no ReferenceEqualityComparer; parsed lists and dictionaries must be
        // told apart by identity, not by their (default) value equality.
        sealed class SameObject : IEqualityComparer<object>
        {
            public new bool Equals(object a, object b) => ReferenceEquals(a, b);
            public int GetHashCode(object o) => System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(o);
        }

        public JsonSubset(string text, string file) { _s = text; _file = file; }

        public int LineOf(object o) => o != null && _lines.TryGetValue(o, out int l) ? l : _line;

        public FormatException Error(int line, string problem) => new MarkerFormatException(_file, line, problem);

        public object ParseDocument()
        {
            var v = Value();
            Skip();
            if (_i < _s.Length) throw Error(_line, "unexpected text after the JSON value");
            return v;
        }

        object Value()
        {
            Skip();
            if (_i >= _s.Length) throw Error(_line, "unexpected end of file");
            char c = _s[_i];
            if (c == '{') return Object();
            if (c == '[') return Array();
            if (c == '"') return String();
            if (c == '-' || char.IsDigit(c)) return Number();
            if (Word("true")) return true;
            if (Word("false")) return false;
            if (Word("null")) return null;
            throw Error(_line, $"unexpected character '{c}'");
        }

        Dictionary<string, object> Object()
        {
            var o = new Dictionary<string, object>(StringComparer.Ordinal);
            _lines[o] = _line;
            _i++;
            Skip();
            if (Peek('}')) { _i++; return o; }
            while (true)
            {
                Skip();
                if (!Peek('"')) throw Error(_line, "expected a property name in quotes");
                string key = String();
                Skip();
                Expect(':');
                o[key] = Value();
                Skip();
                if (Peek(',')) { _i++; continue; }
                Expect('}');
                return o;
            }
        }

        List<object> Array()
        {
            var a = new List<object>();
            _lines[a] = _line;
            _i++;
            Skip();
            if (Peek(']')) { _i++; return a; }
            while (true)
            {
                a.Add(Value());
                Skip();
                if (Peek(',')) { _i++; continue; }
                Expect(']');
                return a;
            }
        }

        string String()
        {
            var sb = new StringBuilder();
            _i++;
            while (_i < _s.Length && _s[_i] != '"')
            {
                char c = _s[_i++];
                if (c == '\n') throw Error(_line, "unterminated string");
                if (c != '\\') { sb.Append(c); continue; }
                if (_i >= _s.Length) break;
                char e = _s[_i++];
                switch (e)
                {
                    case 'n': sb.Append('\n'); break;
                    case 't': sb.Append('\t'); break;
                    case 'r': sb.Append('\r'); break;
                    case 'b': sb.Append('\b'); break;
                    case 'f': sb.Append('\f'); break;
                    case 'u':
                        if (_i + 4 > _s.Length) throw Error(_line, "bad \\u escape");
                        sb.Append((char)int.Parse(_s.Substring(_i, 4), NumberStyles.HexNumber, CultureInfo.InvariantCulture));
                        _i += 4;
                        break;
                    default: sb.Append(e); break;
                }
            }
            if (_i >= _s.Length) throw Error(_line, "unterminated string");
            _i++;
            return sb.ToString();
        }

        double Number()
        {
            int start = _i;
            while (_i < _s.Length && "+-0123456789.eE".IndexOf(_s[_i]) >= 0) _i++;
            var t = _s.Substring(start, _i - start);
            if (!double.TryParse(t, NumberStyles.Float, CultureInfo.InvariantCulture, out double d))
                throw Error(_line, $"malformed number '{t}'");
            return d;
        }

        bool Word(string w)
        {
            if (string.CompareOrdinal(_s, _i, w, 0, w.Length) != 0) return false;
            _i += w.Length;
            return true;
        }

        bool Peek(char c) => _i < _s.Length && _s[_i] == c;

        void Expect(char c)
        {
            if (!Peek(c)) throw Error(_line, _i < _s.Length ? $"expected '{c}' but found '{_s[_i]}'" : $"expected '{c}' before the end of file");
            _i++;
        }

        void Skip()
        {
            while (_i < _s.Length && char.IsWhiteSpace(_s[_i]))
            {
                if (_s[_i] == '\n') _line++;
                _i++;
            }
        }
    }

    /// <summary>A bad marker file: "markers.json:7: pair 3: \"target\" must be a vertex index".</summary>
    public sealed class MarkerFormatException : FormatException
    {
        public string File { get; }
        public int Line { get; }

        public MarkerFormatException(string file, int line, string problem) : base($"{file}:{line}: {problem}")
        {
            File = file;
            Line = line;
        }
    }
}
