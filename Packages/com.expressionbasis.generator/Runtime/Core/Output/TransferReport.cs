using System.Collections.Generic;
using ExpressionBasis.Json;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Output
{
    /// <summary>The JSON report of a run: per shape the max and mean displacement from the target
    /// neutral and the solve residual; the alignment found; the time of each phase.</summary>
    public static class TransferReport
    {
        public static string ToJson(TransferResult r, IReadOnlyList<string> names, IReadOnlyList<KeyValuePair<string, double>> timings,
                                    IReadOnlyDictionary<string, string> inputs, double targetDiagonal,
                                    System.Action<JsonWriter> extra = null)
        {
            var w = new JsonWriter();
            w.BeginObject();
            w.Property("format", "expression-basis-report").Property("version", 1);
            w.Name("inputs").BeginObject();
            foreach (var kv in inputs) w.Property(kv.Key, kv.Value);
            w.EndObject();
            var (degrees, axis) = r.Alignment.AxisAngle();
            w.Name("alignment").BeginObject()
             .Property("scale", r.Alignment.Scale)
             .Property("rotationDegrees", degrees)
             .Name("rotationAxis").InlineArray(new[] { axis.X, axis.Y, axis.Z })
             .Name("rotation").InlineArray(new[] {
                 r.Alignment.Rotation.M00, r.Alignment.Rotation.M01, r.Alignment.Rotation.M02,
                 r.Alignment.Rotation.M10, r.Alignment.Rotation.M11, r.Alignment.Rotation.M12,
                 r.Alignment.Rotation.M20, r.Alignment.Rotation.M21, r.Alignment.Rotation.M22 })
             .Name("translation").InlineArray(new[] { r.Alignment.Translation.X, r.Alignment.Translation.Y, r.Alignment.Translation.Z })
             .Property("rmsError", r.Alignment.RmsError)
             .EndObject();
            w.Name("solve").BeginObject()
             .Property("freeVertices", r.FreeVertexCount)
             .Property("pinnedVertices", r.PinnedCount)
             .Property("anchorVertices", r.AnchorCount)
             .Property("isolatedVertices", r.IsolatedCount)
             .Property("pieces", r.ComponentCount)
             .Property("degenerateTargetTriangles", r.DegenerateTargetTriangles)
             .Property("degenerateSourceTriangles", r.DegenerateSourceTriangles)
             .Property("factorNonZeros", r.FactorNonZeros)
             .Property("targetDiagonal", targetDiagonal)
             .EndObject();
            extra?.Invoke(w);
            w.Name("shapes").BeginArray();
            for (int i = 0; i < names.Count; i++)
            {
                var s = r.Statistics[i];
                w.BeginObject()
                 .Property("name", names[i])
                 .Property("maxDisplacement", s.MaxDisplacement)
                 .Property("meanDisplacement", s.MeanDisplacement)
                 .Property("gradientResidual", s.GradientResidual)
                 .EndObject();
            }
            w.EndArray();
            w.Name("timingsSeconds").BeginObject();
            foreach (var kv in timings) w.Property(kv.Key, kv.Value);
            w.EndObject();
            w.EndObject();
            return w.ToString() + "\n";
        }
    }
}
