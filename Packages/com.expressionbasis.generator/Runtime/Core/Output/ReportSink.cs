using System;
using System.Collections.Generic;
using System.Globalization;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Output
{
    /// <summary>The JSON report of the run (<see cref="TransferReport"/>), written last so that its
    /// timings include writing the other outputs.</summary>
    public sealed class ReportSink : IRunRecordSink, IMeasuredSink
    {
        readonly string _path;
        public ReportSink(string path) { _path = path; }
        public string Name => "--report";
        public IEnumerable<string> Files { get { yield return _path; } }

        public void Write(GenerateResult r)
        {
            var q = r.Request;
            var inputs = new Dictionary<string, string>
            {
                ["sourceNeutral"] = q.SourceNeutralFile,
                ["targetNeutral"] = q.TargetName,
                ["shapes"] = q.ShapeFiles.Count.ToString(CultureInfo.InvariantCulture),
                ["pin"] = q.Transfer.Pin ? "on" : "off",
                ["unmatchedPieces"] = q.Transfer.UnmatchedPieces == Solve.UnmatchedPieceMotion.Follow ? "follow" : "stay",
                ["requireAllPieces"] = (q.Correspondence?.RequireAllPieces ?? false) ? "on" : "off",
                ["markers"] = q.MarkersFile ?? (q.Markers != null ? q.MarkersLabel : null),
                ["map"] = q.MapFile,
            };
            var c = r.Correspondence;
            var m = r.MarkerCheck;
            AtomicFile.WriteAllText(_path, TransferReport.ToJson(r.Transfer, r.ShapeNames, r.Timings, inputs, Bounds.Diagonal(r.TargetPositions),
                c == null && m == null ? (Action<JsonWriter>)null : w =>
                {
                    // The markers' residual after their similarity alignment (RMS and the worst pairs, × the target's diagonal).
                    if (m != null) m.WriteJson(w.Name("markers"));
                    if (c == null) return;
                    w.Name("correspondence").BeginObject()
                     .Property("pairs", c.Map.Count)
                     .Property("propagatedTriangles", c.PropagatedTriangles)
                     .Name("rounds").BeginArray();
                    foreach (var round in c.Rounds) MapFile.Round(w, round);
                    w.EndArray().EndObject();
                    r.Pieces?.Write(w, q.Transfer.UnmatchedPieces);
                }, r.Warnings));
        }
    }
}
