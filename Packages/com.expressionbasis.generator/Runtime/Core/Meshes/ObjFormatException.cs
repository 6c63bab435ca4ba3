using System;

namespace ExpressionBasis.Meshes
{
    /// <summary>Bad input: names the file, the 1-based line and what was wrong, so the message
    /// reads "face.obj:12: malformed number '1,5' in a vertex position".</summary>
    public sealed class ObjFormatException : Exception
    {
        public string File { get; }
        public int Line { get; }
        public string Problem { get; }

        public ObjFormatException(string file, int line, string problem)
            : base(line > 0 ? $"{file}:{line}: {problem}" : $"{file}: {problem}")
        {
            File = file;
            Line = line;
            Problem = problem;
        }
    }
}
