using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using ExpressionBasis.IO;

namespace ExpressionBasis.Json
{
    /// <summary>A JSON syntax error, with the line it was found on.</summary>
    public sealed class JsonException : Exception
    {
        public int Line { get; }
        public JsonException(int line, string message) : base(message) { Line = line; }
    }

    /// <summary>
    /// A small strict JSON parser into plain objects: Dictionary&lt;string, object&gt;,
    /// List&lt;object&gt;, double, string, bool, null. Hand-written for the same reason as
    /// <see cref="JsonWriter"/>: the core depends on Math.NET and CSparse only. Each value records
    /// its line so that errors in marker files can say where. Nesting is limited to
    /// <see cref="MaxDepth"/> levels: the parser recurses, and 50,000 '[' overflowed the stack and
    /// aborted the process (issue 7); the formats read here nest three deep.
    /// </summary>
    public sealed class JsonReader
    {
        /// <summary>The deepest nesting of arrays and objects accepted.</summary>
        public const int MaxDepth = 64;

        readonly string _s;
        int _i, _line = 1, _depth;

        /// <summary>Line of the start of each object and array, for messages.</summary>
        public Dictionary<object, int> Lines { get; } = new Dictionary<object, int>(ReferenceEqualityComparer.Instance);

        JsonReader(string s) { _s = s; }

        public static object Parse(string text, out Dictionary<object, int> lines)
        {
            var r = new JsonReader(text);
            r.Skip();
            var value = r.Value();
            r.Skip();
            if (r._i < r._s.Length) throw new JsonException(r._line, $"unexpected '{Excerpt.Of(r._s.AsSpan(r._i, 1))}' after the JSON value");
            lines = r.Lines;
            return value;
        }

        object Value()
        {
            if (_i >= _s.Length) throw new JsonException(_line, "unexpected end of file");
            char c = _s[_i];
            switch (c)
            {
                case '{': return Object();
                case '[': return Array();
                case '"': return String();
                case 't': Word("true"); return true;
                case 'f': Word("false"); return false;
                case 'n': Word("null"); return null;
                default:
                    if (c == '-' || (c >= '0' && c <= '9')) return Number();
                    throw new JsonException(_line, $"unexpected '{Excerpt.Of(_s.AsSpan(_i, 1))}'");
            }
        }

        Dictionary<string, object> Object()
        {
            var o = new Dictionary<string, object>(StringComparer.Ordinal);
            Lines[o] = _line;
            Enter();
            _i++;
            Skip();
            if (Peek() == '}') { _i++; _depth--; return o; }
            while (true)
            {
                Skip();
                if (Peek() != '"') throw new JsonException(_line, "expected a property name in quotes");
                var key = String();
                Skip();
                Expect(':');
                Skip();
                if (o.ContainsKey(key)) throw new JsonException(_line, $"property \"{Excerpt.Of(key)}\" appears twice");
                o[key] = Value();
                Skip();
                if (Peek() == ',') { _i++; continue; }
                Expect('}');
                _depth--;
                return o;
            }
        }

        List<object> Array()
        {
            var a = new List<object>();
            Lines[a] = _line;
            Enter();
            _i++;
            Skip();
            if (Peek() == ']') { _i++; _depth--; return a; }
            while (true)
            {
                Skip();
                a.Add(Value());
                Skip();
                if (Peek() == ',') { _i++; continue; }
                Expect(']');
                _depth--;
                return a;
            }
        }

        void Enter()
        {
            if (++_depth > MaxDepth)
                throw new JsonException(_line, $"arrays and objects nested deeper than {MaxDepth} levels: not a file this program writes");
        }

        string String()
        {
            _i++;
            var sb = new StringBuilder();
            while (true)
            {
                if (_i >= _s.Length) throw new JsonException(_line, "unterminated string");
                char c = _s[_i++];
                if (c == '"') return sb.ToString();
                if (c == '\n' || c == '\r') throw new JsonException(_line, "line break inside a string");
                if (c != '\\') { sb.Append(c); continue; }
                if (_i >= _s.Length) throw new JsonException(_line, "unterminated string");
                char e = _s[_i++];
                switch (e)
                {
                    case '"': sb.Append('"'); break;
                    case '\\': sb.Append('\\'); break;
                    case '/': sb.Append('/'); break;
                    case 'b': sb.Append('\b'); break;
                    case 'f': sb.Append('\f'); break;
                    case 'n': sb.Append('\n'); break;
                    case 'r': sb.Append('\r'); break;
                    case 't': sb.Append('\t'); break;
                    case 'u':
                        if (_i + 4 > _s.Length || !int.TryParse(_s.Substring(_i, 4), NumberStyles.HexNumber, CultureInfo.InvariantCulture, out int u))
                            throw new JsonException(_line, "bad \\u escape");
                        sb.Append((char)u);
                        _i += 4;
                        break;
                    default: throw new JsonException(_line, $"bad escape '\\{Excerpt.Of(_s.AsSpan(_i - 1, 1))}'");
                }
            }
        }

        double Number()
        {
            int start = _i;
            while (_i < _s.Length && "+-0123456789.eE".IndexOf(_s[_i]) >= 0) _i++;
            var token = _s.AsSpan(start, _i - start);
            if (!double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out double d) || double.IsInfinity(d))
                throw new JsonException(_line, $"malformed number '{Excerpt.Of(token)}'");
            return d;
        }

        void Word(string w)
        {
            if (string.CompareOrdinal(_s, _i, w, 0, w.Length) != 0) throw new JsonException(_line, $"unexpected '{Excerpt.Of(_s.AsSpan(_i, 1))}'");
            _i += w.Length;
        }

        char Peek() => _i < _s.Length ? _s[_i] : '\0';

        void Expect(char c)
        {
            if (Peek() != c) throw new JsonException(_line, _i < _s.Length ? $"expected '{c}' but found '{Excerpt.Of(_s.AsSpan(_i, 1))}'" : $"expected '{c}' at end of file");
            _i++;
        }

        void Skip()
        {
            while (_i < _s.Length)
            {
                char c = _s[_i];
                // Line ends: LF, CRLF (counted at its LF) and a lone CR (old Mac files).
                if (c == '\n' || (c == '\r' && (_i + 1 >= _s.Length || _s[_i + 1] != '\n'))) _line++;
                else if (c != ' ' && c != '\t' && c != '\r' && c != '\uFEFF') break;
                _i++;
            }
        }

        sealed class ReferenceEqualityComparer : IEqualityComparer<object>
        {
            public static readonly ReferenceEqualityComparer Instance = new ReferenceEqualityComparer();
            public new bool Equals(object a, object b) => ReferenceEquals(a, b);
            public int GetHashCode(object o) => System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(o);
        }
    }
}
