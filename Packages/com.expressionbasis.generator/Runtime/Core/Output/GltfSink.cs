using System.Collections.Generic;
using ExpressionBasis.IO;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Output
{
    /// <summary>A glTF 2.0 file: the target with one morph target per expression.</summary>
    public sealed class GltfSink : IResultSink
    {
        readonly string _path;
        public GltfSink(string path) { _path = path; }
        public string Name => "--gltf";
        public IEnumerable<string> Files { get { yield return _path; } }
        public void Write(GenerateResult r) => AtomicFile.WriteAllText(_path, GltfWriter.Write(r.Target, r.Transfer.Shapes, r.ShapeNames));
    }
}
