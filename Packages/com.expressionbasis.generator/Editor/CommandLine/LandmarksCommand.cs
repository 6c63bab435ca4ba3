using System.Collections.Generic;
using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Samples;

namespace ExpressionBasis.Pipeline
{
    /// <summary>`expression-basis landmarks --from-ict DIR --out L.json`: a template's landmarks file.</summary>
    public static class LandmarksCommand
    {
        public const string Usage =
@"usage: expression-basis landmarks --from-ict DIR --out L.json

Writes a template's landmarks (named source vertices, 0-based):
{""format"": ""expression-basis-landmarks"", ""version"": 1, ""landmarks"": [{""name"": ""eye_outer_R"", ""vertex"": 123}, ...]}
--from-ict DIR takes the ICT Face Model's 68 facial landmarks from DIR/vertex_indices.json
(idx_to_landmark_verts, iBUG-68 order) and names them (jaw_R_1 ... chin ... jaw_L_1, brow_*,
nose_*, eye_outer_R, eyelid_upper_R_outer, ..., mouth_corner_L, lip_inner_lower_mid; R and L
are the subject's own). `suggest-markers` proposes each landmark's vertex on a new target.";

        public static int Run(IReadOnlyList<string> args, TextWriter output, TextWriter err)
        {
            string ict = null, outPath = null;
            for (int i = 0; i < args.Count; i++)
            {
                switch (args[i])
                {
                    case "--from-ict": ict = CommandLine.Value(args, ref i); break;
                    case "--out": outPath = CommandLine.Value(args, ref i); break;
                    default: throw new UsageException($"unknown option '{args[i]}' for landmarks (see `expression-basis landmarks --help`)");
                }
            }
            if (ict == null || outPath == null) throw new UsageException("landmarks needs --from-ict DIR and --out L.json");
            if (!Directory.Exists(ict)) throw new UsageException($"{ict}: no such folder");
            var source = Path.Combine(ict, IctLandmarks.File);
            OutputGuard.Check(null, new[] { outPath }, new[] { source }, message => new UsageException(message));
            var set = IctLandmarks.Read(ict);
            AtomicFile.WriteAllText(outPath, set.ToJson());
            output.WriteLine($"wrote {set.Landmarks.Count} landmarks to {Path.GetFullPath(outPath)}");
            return ExitCode.Success;
        }
    }
}
