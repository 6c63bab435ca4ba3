using System.Collections.Generic;

namespace ExpressionBasis.Pipeline
{
    /// <summary>One output of a run (OBJ files, glTF, report, contact sheet, a Unity mesh asset).
    /// The job asks every sink for its files before any work, so that collisions and outputs
    /// that would overwrite an input are refused up front, and calls <see cref="Write"/> only
    /// after the solve has succeeded.</summary>
    public interface IResultSink
    {
        /// <summary>The option that names this output in messages (for example "--gltf").</summary>
        string Name { get; }

        /// <summary>Every file this sink will write (full or relative paths).</summary>
        IEnumerable<string> Files { get; }

        /// <summary>Writes the result; each file whole (temporary file, then rename).</summary>
        void Write(GenerateResult result);
    }

    /// <summary>A sink that reads <see cref="Solve.TransferResult.Statistics"/> (the JSON report):
    /// the job measures the outputs only when one of these is among the sinks.</summary>
    public interface IMeasuredSink : IResultSink { }
}
