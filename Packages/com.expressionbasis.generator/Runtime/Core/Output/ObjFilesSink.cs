using System.Collections.Generic;
using System.Threading.Tasks;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Output
{
    /// <summary>One OBJ per expression: the target's own file (faces, UVs, groups, materials,
    /// comments) with the expression's positions, each written whole.</summary>
    public sealed class ObjFilesSink : IResultSink
    {
        readonly List<string> _files;

        /// <param name="files">One path per expression, in the request's order.</param>
        public ObjFilesSink(IEnumerable<string> files, string name = "--out") { _files = new List<string>(files); Name = name; }

        /// <summary><paramref name="folder"/>/&lt;name&gt;.obj for each expression name.</summary>
        public static ObjFilesSink InFolder(string folder, IEnumerable<string> shapeNames)
        {
            var files = new List<string>();
            foreach (var n in shapeNames) files.Add(System.IO.Path.Combine(folder, n + ".obj"));
            return new ObjFilesSink(files);
        }

        public string Name { get; }
        public IEnumerable<string> Files => _files;

        public void Write(GenerateResult r)
        {
            var target = r.Target;
            var shapes = r.Transfer.Shapes;
            // The template's text once for all files (ObjFileWriter: the same bytes as MeshToString's).
            int threads = r.Request.Transfer.DegreeOfParallelism;
            var writer = new ObjFileWriter(target, threads);
            Parallel.For(0, _files.Count, new ParallelOptions { MaxDegreeOfParallelism = threads }, i =>
                AtomicFile.WriteStream(_files[i], stream => writer.Write(stream, shapes[i])));
        }
    }
}
