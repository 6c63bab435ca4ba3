using System.Globalization;
using System.Text;

namespace ExpressionBasis.Json
{
    /// <summary>
    /// A minimal streaming JSON writer for reports, marker files and maps. Hand-written because
    /// the core may depend on nothing but Math.NET and CSparse: System.Text.Json is not part of
    /// netstandard2.1 in Unity, and Newtonsoft would be a third dependency for a few hundred lines.
    /// </summary>
    public sealed class JsonWriter
    {
        readonly StringBuilder _sb = new StringBuilder();
        readonly bool _indent;
        int _depth;
        bool _first = true;
        bool _afterName;

        public JsonWriter(bool indent = true) { _indent = indent; }

        public JsonWriter BeginObject() { Value(); _sb.Append('{'); _depth++; _first = true; return this; }
        public JsonWriter EndObject() { _depth--; if (!_first) NewLine(); _sb.Append('}'); _first = false; return this; }
        public JsonWriter BeginArray() { Value(); _sb.Append('['); _depth++; _first = true; return this; }
        public JsonWriter EndArray() { _depth--; if (!_first) NewLine(); _sb.Append(']'); _first = false; return this; }

        /// <summary>An array on one line (for numbers), whatever the indentation.</summary>
        public JsonWriter InlineArray(double[] values)
        {
            Value();
            _sb.Append('[');
            for (int i = 0; i < values.Length; i++)
            {
                if (i > 0) _sb.Append(", ");
                AppendNumber(values[i]);
            }
            _sb.Append(']');
            return this;
        }

        public JsonWriter Name(string name)
        {
            Separator();
            AppendString(name);
            _sb.Append(_indent ? ": " : ":");
            _afterName = true;
            return this;
        }

        public JsonWriter String(string s) { Value(); if (s == null) _sb.Append("null"); else AppendString(s); return this; }
        public JsonWriter Number(double d) { Value(); AppendNumber(d); return this; }
        public JsonWriter Number(long n) { Value(); _sb.Append(n.ToString(CultureInfo.InvariantCulture)); return this; }
        public JsonWriter Bool(bool b) { Value(); _sb.Append(b ? "true" : "false"); return this; }

        public JsonWriter Property(string name, string value) => Name(name).String(value);
        public JsonWriter Property(string name, double value) => Name(name).Number(value);
        public JsonWriter Property(string name, long value) => Name(name).Number(value);
        public JsonWriter Property(string name, bool value) => Name(name).Bool(value);

        public override string ToString() => _sb.ToString();

        void Value()
        {
            if (_afterName) { _afterName = false; _first = false; return; }
            Separator();
        }

        void Separator()
        {
            if (_depth == 0 && _sb.Length == 0) { _first = false; return; }
            if (!_first) _sb.Append(',');
            NewLine();
            _first = false;
        }

        void NewLine()
        {
            if (!_indent || _depth == 0 && _sb.Length == 0) return;
            _sb.Append('\n').Append(' ', 2 * _depth);
        }

        void AppendNumber(double d)
        {
            // JSON has no NaN or infinity; a report never claims a number it does not have.
            if (double.IsNaN(d) || double.IsInfinity(d)) _sb.Append("null");
            else _sb.Append((d == 0 ? 0 : d).ToString("R", CultureInfo.InvariantCulture));
        }

        void AppendString(string s)
        {
            _sb.Append('"');
            for (int i = 0; i < s.Length; i++)
            {
                char c = s[i];
                // A lone surrogate (such as a byte that was not UTF-8, see IO.RawUtf8) is written
                // as an escape: the file stays valid UTF-8 and reads back to the same string.
                if (char.IsSurrogate(c) && !(char.IsHighSurrogate(c) && i + 1 < s.Length && char.IsLowSurrogate(s[i + 1])))
                {
                    if (char.IsLowSurrogate(c) && i > 0 && char.IsHighSurrogate(s[i - 1])) { _sb.Append(c); continue; }
                    _sb.Append("\\u").Append(((int)c).ToString("x4", CultureInfo.InvariantCulture));
                    continue;
                }
                switch (c)
                {
                    case '"': _sb.Append("\\\""); break;
                    case '\\': _sb.Append("\\\\"); break;
                    case '\n': _sb.Append("\\n"); break;
                    case '\r': _sb.Append("\\r"); break;
                    case '\t': _sb.Append("\\t"); break;
                    default:
                        if (c < 0x20) _sb.Append("\\u").Append(((int)c).ToString("x4", CultureInfo.InvariantCulture));
                        else _sb.Append(c);
                        break;
                }
            }
            _sb.Append('"');
        }
    }
}
