using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The older, simpler procedural head (<see cref="SampleHead"/>: six expressions, about 3,300
    /// vertices) as files, in the layout of the built-in sample. No longer what `generate` shows
    /// (that is <see cref="SampleFiles"/>); kept as the tests' fixture, whose figures and markers
    /// were worked out on it.
    /// </summary>
    public static class SampleHeadFiles
    {
        public static void Write(string folder)
        {
            var src = SampleHead.SourceProportions;
            AtomicFile.WriteAllText(Path.Combine(folder, "source_neutral.obj"), MeshToString.Write(SampleHead.Neutral(src, "source_neutral"), SampleHead.Neutral(src, "n").Positions));
            foreach (var e in SampleHead.ExpressionNames)
            {
                var mesh = SampleHead.Expression(src, e, e);
                AtomicFile.WriteAllText(Path.Combine(folder, "source_expressions", e + ".obj"), MeshToString.Write(mesh, mesh.Positions));
            }
            var target = SampleHead.Neutral(SampleHead.TargetProportions, "target_neutral");
            AtomicFile.WriteAllText(Path.Combine(folder, "target_neutral.obj"), MeshToString.Write(target, target.Positions));
        }
    }
}
