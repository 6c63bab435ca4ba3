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
                                    System.Action<JsonWriter> extra = null, IReadOnlyList<string> warnings = null)
        {
            var w = new JsonWriter();
            w.BeginObject();
            w.Property("format", "expression-basis-report").Property("version", 1);
            w.Name("inputs").BeginObject();
            foreach (var kv in inputs) w.Property(kv.Key, kv.Value);
            w.EndObject();
            Correspondence.MapFile.Alignment(w.Name("alignment"), r.Alignment);
            w.Name("solve").BeginObject()
             .Property("freeVertices", r.FreeVertexCount)
             .Property("pinnedVertices", r.PinnedCount)
             .Property("anchorVertices", r.AnchorCount)
             .Property("isolatedVertices", r.IsolatedCount)
             .Property("pieces", r.ComponentCount)
             .Property("uncoveredVertices", r.UncoveredCount)
             .Property("unmatchedVertices", r.UnmatchedCount)
             .Property("unmatchedPieces", r.UnmatchedPieceCount)
             .Property("followingPieces", r.FollowingPieceCount)
             .Property("identityTriangles", r.IdentityTriangleCount)
             .Property("degenerateTargetTriangles", r.DegenerateTargetTriangles)
             .Property("degenerateSourceTriangles", r.DegenerateSourceTriangles)
             .Property("factorNonZeros", r.FactorNonZeros)
             .Property("targetDiagonal", targetDiagonal)
             .EndObject();
            extra?.Invoke(w);
            w.Name("warnings").BeginArray();
            if (warnings != null) foreach (var warning in warnings) w.String(warning);
            w.EndArray();
            w.Name("shapes").BeginArray();
            for (int i = 0; i < names.Count; i++)
            {
                var s = r.Statistics[i];
                w.BeginObject()
                 .Property("name", names[i])
                 .Property("maxDisplacement", s.MaxDisplacement)
                 .Property("meanDisplacement", s.MeanDisplacement)
                 .Property("gradientResidual", s.GradientResidual);
                var c = r.Closure;
                if (c != null)
                {
                    // Closure (Solve/Closure.cs): the template's contacts, those met on the target,
                    // and the target vertices pushed back out of a part they would pass through.
                    w.Name("closure").BeginObject()
                     .Property("contactPairs", c.Pairs[i].Count)
                     .Property("constraints", c.ConstraintCounts[i]);
                    if (c.PassThroughTarget != null)
                        w.Property("passThroughFound", c.PassThroughTarget[i])
                         .Property("pushedOut", c.PassThroughPushed[i])
                         .Property("stillPassingThrough", c.PassThroughLeft[i]);
                    w.EndObject();
                }
                w.EndObject();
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
