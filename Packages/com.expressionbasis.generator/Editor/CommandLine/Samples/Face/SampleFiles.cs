using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The sample's files, as `expression-basis generate` (no arguments) and the Unity sample
    /// write them: the source face's neutral and expressions, a target of other proportions on the
    /// same topology, and a target of another tessellation with the markers that relate it to the source.
    /// </summary>
    public static class SampleFiles
    {
        public const string SourceNeutral = "source_neutral.obj";
        public const string SourceExpressions = "source_expressions";
        public const string TargetNeutral = "target_neutral.obj";
        public const string OtherTargetNeutral = "other_topology_target.obj";
        public const string OtherTargetMarkers = "other_topology_markers.json";

        public static void Write(string folder)
        {
            var source = SampleFace.Build(SampleFaceProportions.Source);
            var neutral = SampleFace.Neutral(source, "source_neutral");
            Obj(Path.Combine(folder, SourceNeutral), neutral, neutral.Positions);
            foreach (var e in SampleFace.ExpressionNames)
                Obj(Path.Combine(folder, SourceExpressions, e + ".obj"), SampleFace.Neutral(source, e), SampleFace.Expression(source, e));
            var target = SampleFace.Neutral(SampleFaceProportions.Target, "target_neutral");
            Obj(Path.Combine(folder, TargetNeutral), target, target.Positions);
            var other = SampleFace.Build(SampleFaceProportions.OtherTopology);
            var otherMesh = SampleFace.Neutral(other, "other_topology_target");
            Obj(Path.Combine(folder, OtherTargetNeutral), otherMesh, otherMesh.Positions);
            AtomicFile.WriteAllText(Path.Combine(folder, OtherTargetMarkers), SampleFaceMarkers.Between(source, other).ToJson());
        }

        static void Obj(string path, ObjMesh mesh, System.Collections.Generic.IReadOnlyList<Geometry.Vec3> positions) =>
            AtomicFile.WriteAllText(path, MeshToString.Write(mesh, positions));
    }
}
