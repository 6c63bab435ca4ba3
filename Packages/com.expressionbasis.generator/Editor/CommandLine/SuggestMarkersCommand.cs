using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Pipeline
{
    /// <summary>`expression-basis suggest-markers`: finds the target's pose and proposes a marker for every landmark.</summary>
    public static class SuggestMarkersCommand
    {
        public const string Usage =
@"usage: expression-basis suggest-markers --source-neutral S.obj --landmarks L.json --target-neutral T.obj --out M.json
                                      [--markers few.json] [--preview P.png] [--report R.json] [--quiet]

Proposes a marker for each of the template's landmarks (L.json, from `expression-basis
landmarks`) on a target of another topology, for `generate --markers M.json` or `correspond`.
The target may be in any place, unit and orientation: the template's pose on it is found with no
clicks (28 starting rotations: the 24 axis-aligned ones and 4 from the principal axes, each
refined by ICP with scale; the best by the median distance, the left/right symmetry breaking
ties). The residual and the lead over the next distinct pose are printed, and an ambiguous pose
is said to be one. --markers few.json: 3 to 10 pairs clicked by hand (eye corners, mouth
corners, nose tip) set the pose instead, and are kept as given.
Then the template is fitted onto the target (the correspondence solve, markers not held), and
each fitted landmark takes the nearest target vertex on the surface that faces the same way
(the right lip, the right eyelid). Each pair in M.json has the landmark's name and a confidence
(0-1: low where the fit is far from the target or another surface lies close); the log lists
the least confident first: check those before use. --preview P.png draws the template and the
target side by side, front and side views, each landmark a numbered dot (coloured by confidence on
the target) with a legend of the numbers and names; --report R.json gives the pose, its candidates,
every marker's figures and the time of each phase.";

        /// <summary>Clicked pairs: enough to set a pose, few enough to be clicks.</summary>
        public const int MinClicks = 3, MaxClicks = 10;

        public static int Run(IReadOnlyList<string> args, TextWriter output, TextWriter err, CancellationToken cancel = default)
        {
            string source = null, landmarks = null, target = null, outPath = null, clicks = null, report = null, preview = null;
            bool quiet = false;
            for (int i = 0; i < args.Count; i++)
            {
                switch (args[i])
                {
                    case "--source-neutral": source = CommandLine.Value(args, ref i); break;
                    case "--landmarks": landmarks = CommandLine.Value(args, ref i); break;
                    case "--target-neutral": target = CommandLine.Value(args, ref i); break;
                    case "--out": outPath = CommandLine.Value(args, ref i); break;
                    case "--markers": clicks = CommandLine.Value(args, ref i); break;
                    case "--report": report = CommandLine.Value(args, ref i); break;
                    case "--preview": preview = CommandLine.Value(args, ref i); break;
                    case "--quiet": quiet = true; break;
                    default: throw new UsageException($"unknown option '{args[i]}' for suggest-markers (see `expression-basis suggest-markers --help`)");
                }
            }
            if (source == null || landmarks == null || target == null || outPath == null)
                throw new UsageException("suggest-markers needs --source-neutral, --landmarks, --target-neutral and --out");
            var inputs = new List<string> { source, landmarks, target };
            if (clicks != null) inputs.Add(clicks);
            foreach (var f in inputs)
            {
                if (Directory.Exists(f)) throw new UsageException($"{f} is a folder, not a file");
                if (!File.Exists(f)) throw new UsageException($"{f}: no such file");
            }
            var outputs = new List<KeyValuePair<string, string>> { new KeyValuePair<string, string>("--out", outPath) };
            if (report != null) outputs.Add(new KeyValuePair<string, string>("--report", report));
            if (preview != null) outputs.Add(new KeyValuePair<string, string>("--preview", preview));
            OutputGuard.CheckCollisions(outputs, message => new UsageException(message));
            OutputGuard.Check(null, outputs.Select(o => o.Value), inputs, message => new UsageException(message));
            var log = quiet ? TextWriter.Null : err;

            var clock = System.Diagnostics.Stopwatch.StartNew();
            var s = ObjMesh.Read(source, keepLayout: false);
            var t = ObjMesh.Read(target, keepLayout: false);
            var set = LandmarkSet.Read(landmarks);
            set.Validate(s.VertexCount, landmarks);
            MarkerSet clicked = null;
            if (clicks != null)
            {
                clicked = MarkerSet.Read(clicks);
                if (clicked.Pairs.Count < MinClicks || clicked.Pairs.Count > MaxClicks)
                    throw new MarkerException(clicks, 0, $"{clicked.Pairs.Count} pairs: --markers takes {MinClicks} to {MaxClicks} clicked pairs to set the pose");
                MeshCorrespondence.Validate(s.Positions, s.Triangles, t.Positions, t.Triangles, clicked, clicks);
            }
            double read = clock.Elapsed.TotalSeconds;
            var result = MarkerSuggestion.Run(s.Positions, s.Triangles, set, t.Positions, t.Triangles, clicked, cancel);
            var markers = result.ToMarkerSet();
            AtomicFile.WriteAllText(outPath, markers.ToJson());
            if (preview != null) AtomicFile.WriteBytes(preview, Output.MarkerPreview.Render(s.Positions, s.Triangles, t.Positions, t.Triangles, result));
            if (report != null) AtomicFile.WriteAllText(report, Report(result, read, clock.Elapsed.TotalSeconds));

            log.WriteLine(PoseLine(result.Pose));
            if (result.Pose.Ambiguous)
                err.WriteLine("warning: the pose is ambiguous: another pose fits about as well " +
                              $"({Percent(result.Pose.Candidates[1].Residual)} against {Percent(result.Pose.Residual)}); check the suggestion, or click 3 to 10 pairs and pass them with --markers");
            if (result.Dropped.Count > 0)
                err.WriteLine($"warning: {result.Dropped.Count} landmark(s) left out, each on a target vertex a more confident one took " +
                              $"(the target is coarser than the landmarks there): {string.Join(", ", result.Dropped.Select(m => m.Name))}");
            log.WriteLine("least confident first (check these):");
            foreach (var m in result.Markers.OrderBy(m => m.Confidence))
                log.WriteLine(FormattableString.Invariant($"  {m.Confidence:F2}  {m.Name,-24} source {m.Source,6} → target {m.Target,6}") +
                              (m.Clicked ? "  (clicked)" : FormattableString.Invariant($"  fit {Percent(m.FitDistance)}, other surface {Percent(m.Gap)} of the diagonal")));
            output.WriteLine($"wrote {markers.Pairs.Count} suggested markers to {Path.GetFullPath(outPath)}");
            return ExitCode.Success;
        }

        static string Percent(double f) => double.IsPositiveInfinity(f) ? "none" : (100 * f).ToString("0.###", CultureInfo.InvariantCulture) + "%";

        public static string PoseLine(PoseResult pose)
        {
            var (degrees, axis) = pose.Transform.AxisAngle();
            string lead = double.IsPositiveInfinity(pose.Lead) ? "no other pose reached" : FormattableString.Invariant($"{pose.Lead:0.#}× ahead of the next pose");
            return FormattableString.Invariant($"pose ({pose.Source}): scale {pose.Transform.Scale:G4}, rotation {degrees:F1}° about ({axis.X:F2}, {axis.Y:F2}, {axis.Z:F2}), ") +
                   $"residual {Percent(pose.Residual)} of the template's size, {lead}" +
                   (pose.DecidedBySymmetry ? " (decided by the left/right symmetry)" : "") + (pose.Ambiguous ? "; AMBIGUOUS" : "");
        }

        static string Report(SuggestionResult r, double readSeconds, double seconds)
        {
            var w = new JsonWriter();
            w.BeginObject().Property("format", "expression-basis-suggestion-report").Property("version", 1);
            w.Name("pose").BeginObject().Property("source", r.Pose.Source).Property("scale", r.Pose.Transform.Scale)
             .Property("residual", r.Pose.Residual).Property("lead", double.IsPositiveInfinity(r.Pose.Lead) ? -1 : r.Pose.Lead)
             .Property("ambiguous", r.Pose.Ambiguous).Property("decidedBySymmetry", r.Pose.DecidedBySymmetry);
            w.Name("candidates").BeginArray();
            foreach (var c in r.Pose.Candidates)
            {
                w.BeginObject().Property("start", c.Label).Property("residual", c.Residual).Property("scale", c.Transform.Scale);
                if (!double.IsNaN(c.Symmetry)) w.Property("symmetry", c.Symmetry);
                w.EndObject();
            }
            w.EndArray().EndObject();
            w.Name("markers").BeginArray();
            foreach (var m in r.Markers)
                w.BeginObject().Property("name", m.Name).Property("source", m.Source).Property("target", m.Target).Property("confidence", m.Confidence)
                 .Property("fitDistance", m.FitDistance).Property("gap", double.IsPositiveInfinity(m.Gap) ? -1 : m.Gap).Property("clicked", m.Clicked).EndObject();
            w.EndArray();
            w.Name("rounds").BeginArray();
            foreach (var round in r.Rounds) MapFile.Round(w, round);
            w.EndArray();
            w.Name("phases").BeginObject().Property("read", readSeconds);
            foreach (var p in r.Phases) w.Property(p.Key, p.Value);
            w.EndObject().Property("seconds", seconds).EndObject();
            return w.ToString() + "\n";
        }
    }
}
