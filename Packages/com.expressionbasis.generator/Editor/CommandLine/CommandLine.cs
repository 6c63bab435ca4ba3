using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;

namespace ExpressionBasis.Pipeline
{
    /// <summary>
    /// The `expression-basis` command line. It lives in the editor-only ExpressionBasis.CommandLine
    /// assembly, which the .NET program and Unity's batch-mode entry point share, so that both
    /// parse the same options and return the same exit codes; no player build carries it.
    /// </summary>
    public static class CommandLine
    {
        public const string GenerateUsage =
@"usage: expression-basis generate --source-neutral S.obj --source-shapes PATH... --target-neutral T.obj --out DIR
                                [--markers M.json [--accept-markers] | --map map.json] [--no-pin] [--pin-tolerance F]
                                [--require-all-pieces] [--unmatched-pieces stay|follow]
                                [--no-align] [--no-locality] [--no-closure] [--report R.json] [--gltf G.gltf] [--preview P.png]
                                [--preview-views front,three-quarter] [--threads N] [--quiet]

Gives the target neutral the source's expressions by deformation transfer and writes
DIR/<shape>.obj for each source shape (named by the file's stem).

  --source-neutral S.obj   the source (template) face at rest
  --source-shapes PATH     a file, a folder (every .obj in it) or a glob (*, ?, **); repeatable,
                           and several paths may follow one flag
  --target-neutral T.obj   the new character's neutral face
  --out DIR                output folder (created if needed; inputs are never overwritten)
  --markers M.json         correspondence markers, when the meshes differ in topology
  --accept-markers         use markers that fit badly: after the similarity alignment from the
                           markers, an RMS residual above 4% of the target's bounding-box diagonal
                           is warned about, above 10% refused (exit 3) unless this is given;
                           markers swapped left/right or written 1-based are recognised
  --map map.json           a saved triangle map (from `expression-basis correspond`)
  --require-all-pieces     refuse a source piece (connected part: a tooth, an eyeball) that no
                           marker touches; by default it is left out of the transfer
  --unmatched-pieces M     what target pieces that no marker touches (their own teeth, lashes,
                           hair cards) do: stay at the neutral (default), or follow: move
                           rigidly with the transferred surface nearest to them
  --no-pin                 do not hold still vertices at the target neutral
  --pin-tolerance F        a vertex is still if no expression moves it more than F × the
                           source's bounding-box diagonal (default 1e-6)
  --no-align               do not align the source to the target (similarity transform)
  --no-locality            let each shape move where the solve puts it; by default a target
                           vertex whose template region is still (below 1% of the shape's largest
                           motion) stays still, with a smooth falloff up to 5%
  --no-closure             do not make the target meet where a source expression brings two
                           surfaces into contact (the lids in a blink, the lips in mouthClose)
  --report R.json          write a JSON report (per-shape displacement and residual, timings)
  --gltf G.gltf            also write a glTF 2.0 file with one morph target per expression
  --preview P.png          also write a contact sheet: a grid of labelled cells (8 to a row), the
                           neutral then each expression, the source (template) above the target,
                           seen from the front (+z, y up); red shows where each expression moves
  --preview-views V,...    the sheet's views, side by side in each cell: front, three-quarter
                           (turned 40 degrees about the up axis); default front
  --threads N              cores to use (default 0: all)
  --quiet                  no progress on stderr

With no arguments, runs on the project's own procedural sample and says where it wrote it.
Exit codes: 0 success, 2 usage error, 3 bad input, 130 interrupted (Ctrl-C), 143 terminated
(SIGTERM), 1 anything else.";

        public const string CorrespondUsage =
@"usage: expression-basis correspond --source-neutral S.obj --target-neutral T.obj --markers M.json --out map.json
                                  [--accept-markers] [--require-all-pieces] [--no-align] [--report R.json] [--quiet]

Computes the correspondence between two meshes of different topology from markers (pairs of
source and target vertex indices, 0-based in the order of the `v` lines):
{""format"": ""expression-basis-markers"", ""version"": 1, ""pairs"": [{""source"": 123, ""target"": 456}, ...]}
It deforms the source onto the target (smoothness, identity and closest-point terms, markers
held) and saves the triangle map M for `generate --map map.json`. Each round's energy and the
fit's distance to the target go to stderr and to the report. The meshes may differ in place,
orientation and unit: the markers' similarity alignment comes first (--no-align: they do not).
Markers whose residual after that alignment is above 4% of the target's bounding-box diagonal
(RMS) are warned about, above 10% refused (exit 3) unless --accept-markers, naming the worst
pairs; markers swapped left/right or written 1-based are recognised. Source pieces that no
marker touches are left out of the map (--require-all-pieces refuses them).";

        public const string MainUsage =
@"usage: expression-basis <command> [options]

commands:
  generate    transfer the source's expressions onto a target face (try it with no arguments)
  correspond  compute and save the triangle map between meshes of different topology
  landmarks   write a template's landmarks file (--from-ict: the ICT Face Model's 68)
  suggest-markers  find the target's pose and propose a marker for every landmark
  example-character  write a character of other topology made from the ICT Face Model, with markers
  bench       time each phase of generate, or the ICT Face Model (--ict DIR)

`expression-basis <command> --help` describes a command.";

        /// <summary>Runs a command; returns its exit code. Progress goes to <paramref name="err"/>.</summary>
        public static int Run(string[] args, TextWriter output, TextWriter err, CancellationToken cancel = default)
        {
            try
            {
                if (args.Length == 0 || IsHelp(args[0]))
                {
                    output.WriteLine(MainUsage);
                    return args.Length == 0 ? ExitCode.Usage : ExitCode.Success;
                }
                var rest = new ArraySegment<string>(args, 1, args.Length - 1);
                switch (args[0])
                {
                    case "generate":
                        if (rest.Count == 1 && IsHelp(rest[0])) { output.WriteLine(GenerateUsage); return ExitCode.Success; }
                        return rest.Count == 0 ? GenerateSample(output, err, cancel) : Generate(ParseGenerate(rest), output, err, cancel);
                    case "example-character":
                        if (rest.Count == 0 || (rest.Count == 1 && IsHelp(rest[0]))) { output.WriteLine(ExampleCharacterCommand.Usage); return rest.Count == 0 ? ExitCode.Usage : ExitCode.Success; }
                        return ExampleCharacterCommand.Run(rest, output);
                    case "correspond":
                        if (rest.Count == 0 || (rest.Count == 1 && IsHelp(rest[0]))) { output.WriteLine(CorrespondUsage); return rest.Count == 0 ? ExitCode.Usage : ExitCode.Success; }
                        return Correspond(rest, output, err, cancel);
                    case "landmarks":
                        if (rest.Count == 0 || (rest.Count == 1 && IsHelp(rest[0]))) { output.WriteLine(LandmarksCommand.Usage); return rest.Count == 0 ? ExitCode.Usage : ExitCode.Success; }
                        return LandmarksCommand.Run(rest, output, err);
                    case "suggest-markers":
                        if (rest.Count == 0 || (rest.Count == 1 && IsHelp(rest[0]))) { output.WriteLine(SuggestMarkersCommand.Usage); return rest.Count == 0 ? ExitCode.Usage : ExitCode.Success; }
                        return SuggestMarkersCommand.Run(rest, output, err, cancel);
                    default:
                        throw new UsageException($"unknown command '{args[0]}'\n\n{MainUsage}");
                }
            }
            catch (Exception e)
            {
                return Report(e, err);
            }
        }

        /// <summary>Prints an exception as a one-line error and maps it to an exit code.</summary>
        public static int Report(Exception e, TextWriter err)
        {
            if (e is AggregateException a && a.InnerExceptions.Count > 0) e = a.Flatten().InnerExceptions[0];
            switch (e)
            {
                case UsageException u:
                    err.WriteLine("error: " + u.Message);
                    return ExitCode.Usage;
                case ObjFormatException o:
                    err.WriteLine("error: " + o.Message);
                    return ExitCode.BadInput;
                case Correspondence.MarkerException m:
                    err.WriteLine("error: " + m.Message);
                    return ExitCode.BadInput;
                case InputException i:
                    err.WriteLine("error: " + i.Message);
                    return ExitCode.BadInput;
                case OperationCanceledException _:
                    err.WriteLine("cancelled: nothing half-written was left behind");
                    return ExitCode.Cancelled;
                default:
                    err.WriteLine("error: " + e.Message);
                    return ExitCode.Failure;
            }
        }

        static bool IsHelp(string a) => a == "--help" || a == "-h" || a == "help";

        public static int Generate(GenerateOptions options, TextWriter output, TextWriter err, CancellationToken cancel = default)
        {
            if (options.OutputFolder == null) throw new UsageException("--out is required");
            var request = GenerateCommand.Request(options);
            var job = new GenerateJob { Log = options.Quiet ? TextWriter.Null : err, Cancel = cancel };
            var result = job.Run(request);
            foreach (var w in result.Warnings) err.WriteLine("warning: " + w);
            output.WriteLine(GenerateCommand.Summary(result, options.OutputFolder));
            if (options.ReportPath != null) output.WriteLine($"report: {Path.GetFullPath(options.ReportPath)}");
            return ExitCode.Success;
        }

        /// <summary>`generate` with no arguments: write the procedural sample, then transfer it.</summary>
        static int GenerateSample(TextWriter output, TextWriter err, CancellationToken cancel)
        {
            var root = Path.GetFullPath("expression-basis-sample");
            err.WriteLine($"no arguments: running on the built-in procedural sample in {root}");
            var input = Path.Combine(root, "input");
            WriteSample(input);
            var options = new GenerateOptions
            {
                SourceNeutral = Path.Combine(input, "source_neutral.obj"),
                TargetNeutral = Path.Combine(input, "target_neutral.obj"),
                OutputFolder = Path.Combine(root, "output"),
                ReportPath = Path.Combine(root, "report.json"),
                GltfPath = Path.Combine(root, "target_expressions.gltf"),
                PreviewPath = Path.Combine(root, "contact_sheet.png"),
            };
            options.SourceShapes.Add(Path.Combine(input, "source_expressions"));
            int code = Generate(options, output, err, cancel);
            output.WriteLine($"sample inputs: {input}");
            output.WriteLine($"glTF with morph targets: {options.GltfPath}");
            output.WriteLine($"contact sheet: {options.PreviewPath}");
            if (code != ExitCode.Success) return code;
            // The same expressions onto a face of another tessellation, through the markers.
            var other = Path.Combine(root, "other_topology");
            var otherOptions = new GenerateOptions
            {
                SourceNeutral = options.SourceNeutral,
                TargetNeutral = Path.Combine(input, SampleFiles.OtherTargetNeutral),
                MarkersPath = Path.Combine(input, SampleFiles.OtherTargetMarkers),
                OutputFolder = Path.Combine(other, "output"),
                ReportPath = Path.Combine(other, "report.json"),
                GltfPath = Path.Combine(other, "target_expressions.gltf"),
                PreviewPath = Path.Combine(other, "contact_sheet.png"),
            };
            otherOptions.SourceShapes.Add(Path.Combine(input, SampleFiles.SourceExpressions));
            code = Generate(otherOptions, output, err, cancel);
            output.WriteLine($"other topology (with markers): contact sheet {otherOptions.PreviewPath}");
            if (code != ExitCode.Success) return code;
            // And with markers the tool suggests from the template's landmarks (no clicks).
            var suggested = Path.Combine(root, "other_topology_suggested");
            var suggestedMarkers = Path.Combine(suggested, "suggested_markers.json");
            code = SuggestMarkersCommand.Run(new[]
            {
                "--source-neutral", options.SourceNeutral, "--landmarks", Path.Combine(input, SampleFiles.SourceLandmarks),
                "--target-neutral", otherOptions.TargetNeutral, "--out", suggestedMarkers, "--quiet",
            }, output, err, cancel);
            if (code != ExitCode.Success) return code;
            var suggestedOptions = new GenerateOptions
            {
                SourceNeutral = options.SourceNeutral,
                TargetNeutral = otherOptions.TargetNeutral,
                MarkersPath = suggestedMarkers,
                OutputFolder = Path.Combine(suggested, "output"),
                ReportPath = Path.Combine(suggested, "report.json"),
                PreviewPath = Path.Combine(suggested, "contact_sheet.png"),
            };
            suggestedOptions.SourceShapes.Add(Path.Combine(input, SampleFiles.SourceExpressions));
            code = Generate(suggestedOptions, output, err, cancel);
            output.WriteLine($"other topology (suggested markers {suggestedMarkers}): contact sheet {suggestedOptions.PreviewPath}");
            return code;
        }

        /// <summary>Writes the sample's source neutral and expressions and its two targets (<see cref="SampleFiles"/>).</summary>
        public static void WriteSample(string folder) => SampleFiles.Write(folder);

        static int Correspond(IReadOnlyList<string> args, TextWriter output, TextWriter err, CancellationToken cancel)
        {
            string source = null, target = null, markers = null, outPath = null, report = null;
            bool quiet = false, align = true, accept = false, requireAllPieces = false;
            for (int i = 0; i < args.Count; i++)
            {
                switch (args[i])
                {
                    case "--no-align": align = false; break;
                    case "--accept-markers": accept = true; break;
                    case "--source-neutral": source = Value(args, ref i); break;
                    case "--target-neutral": target = Value(args, ref i); break;
                    case "--markers": markers = Value(args, ref i); break;
                    case "--out": outPath = Value(args, ref i); break;
                    case "--report": report = Value(args, ref i); break;
                    case "--quiet": quiet = true; break;
                    case "--require-all-pieces": requireAllPieces = true; break;
                    default: throw new UsageException($"unknown option '{args[i]}' for correspond (see `expression-basis correspond --help`)");
                }
            }
            if (source == null || target == null || markers == null || outPath == null)
                throw new UsageException("correspond needs --source-neutral, --target-neutral, --markers and --out");
            foreach (var f in new[] { source, target, markers })
            {
                if (Directory.Exists(f)) throw new UsageException($"{f} is a folder, not a file");
                if (!File.Exists(f)) throw new UsageException($"{f}: no such file");
            }
            var outputs = new List<KeyValuePair<string, string>> { new KeyValuePair<string, string>("--out", outPath) };
            if (report != null) outputs.Add(new KeyValuePair<string, string>("--report", report));
            OutputGuard.CheckCollisions(outputs, message => new UsageException(message));
            OutputGuard.Check(null, report != null ? new[] { outPath, report } : new[] { outPath }, new[] { source, target, markers },
                              message => new UsageException(message));
            var log = quiet ? TextWriter.Null : err;
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var s = ObjMesh.Read(source, keepLayout: false);
            var t = ObjMesh.Read(target, keepLayout: false);
            var markerSet = MarkerSet.Read(markers);
            var check = CorrespondenceStep.CheckMarkers(s.Positions, s.Triangles, t.Positions, t.Triangles, markerSet, markers, accept, log);
            var c = CorrespondenceStep.Compute(s.Positions, s.Triangles, t.Positions, t.Triangles, markerSet, markers,
                                               new CorrespondenceOptions { Align = align, RequireAllPieces = requireAllPieces }, log, null, cancel);
            AtomicFile.WriteAllText(outPath, Correspondence.MapFile.ToJson(c));
            if (report != null)
            {
                var w = new Json.JsonWriter();
                w.BeginObject().Property("format", "expression-basis-correspondence-report").Property("version", 1)
                 .Property("pairs", c.Map.Count).Property("propagatedTriangles", c.PropagatedTriangles)
                 .Property("seconds", clock.Elapsed.TotalSeconds);
                check.WriteJson(w.Name("markers"));
                w.Name("warnings").BeginArray();
                foreach (var warning in check.Warnings) w.String(warning);
                w.EndArray();
                w.Name("rounds").BeginArray();
                foreach (var round in c.Rounds) Correspondence.MapFile.Round(w, round);
                w.EndArray().EndObject();
                AtomicFile.WriteAllText(report, w.ToString() + "\n");
            }
            foreach (var warning in check.Warnings) err.WriteLine("warning: " + warning);
            output.WriteLine($"wrote the correspondence ({c.Map.Count} triangle pairs) to {Path.GetFullPath(outPath)}");
            return ExitCode.Success;
        }

        public static GenerateOptions ParseGenerate(IReadOnlyList<string> args)
        {
            var o = new GenerateOptions();
            for (int i = 0; i < args.Count; i++)
            {
                string a = args[i];
                switch (a)
                {
                    case "--source-neutral": o.SourceNeutral = Value(args, ref i); break;
                    case "--target-neutral": o.TargetNeutral = Value(args, ref i); break;
                    case "--out": o.OutputFolder = Value(args, ref i); break;
                    case "--report": o.ReportPath = Value(args, ref i); break;
                    case "--gltf": o.GltfPath = Value(args, ref i); break;
                    case "--preview": o.PreviewPath = Value(args, ref i); break;
                    case "--preview-views": ParsePreviewViews(Value(args, ref i), o.PreviewViews); break;
                    case "--markers": o.MarkersPath = Value(args, ref i); break;
                    case "--map": o.MapPath = Value(args, ref i); break;
                    case "--no-pin": o.Pin = false; break;
                    case "--no-locality": o.Locality = false; break;
                    case "--no-align": o.Align = false; break;
                    case "--no-closure": o.Closure = false; break;
                    case "--accept-markers": o.AcceptMarkers = true; break;
                    case "--quiet": o.Quiet = true; break;
                    case "--require-all-pieces": o.RequireAllPieces = true; break;
                    case "--unmatched-pieces":
                        var mode = Value(args, ref i);
                        if (mode == "stay") o.UnmatchedPieces = Solve.UnmatchedPieceMotion.Stay;
                        else if (mode == "follow") o.UnmatchedPieces = Solve.UnmatchedPieceMotion.Follow;
                        else throw new UsageException($"--unmatched-pieces '{mode}' is not stay or follow");
                        break;
                    case "--threads":
                        var n = Value(args, ref i);
                        if (!int.TryParse(n, NumberStyles.None, CultureInfo.InvariantCulture, out int threads) || threads < 0)
                            throw new UsageException($"--threads '{n}' is not a count of cores (0: all)");
                        o.Threads = threads;
                        break;
                    case "--pin-tolerance":
                        var t = Value(args, ref i);
                        if (!double.TryParse(t, NumberStyles.Float, CultureInfo.InvariantCulture, out double tol))
                            throw new UsageException($"--pin-tolerance '{t}' is not a number");
                        o.PinTolerance = tol;
                        break;
                    case "--source-shapes":
                        o.SourceShapes.Add(Value(args, ref i));
                        while (i + 1 < args.Count && !args[i + 1].StartsWith("--", StringComparison.Ordinal)) o.SourceShapes.Add(args[++i]);
                        break;
                    default:
                        throw new UsageException($"unknown option '{a}' for generate (see `expression-basis generate --help`)");
                }
            }
            // --markers with --map, and --preview-views without --preview, are refused where the
            // options become a request (GenerateCommand.Request and the job), for every entry point.
            return o;
        }

        /// <summary>`--preview-views front,three-quarter`: the views in the order given (a view
        /// named twice is drawn once); an unknown or empty name is a usage error.</summary>
        static void ParsePreviewViews(string list, List<Output.ContactSheetView> views)
        {
            foreach (var part in list.Split(','))
            {
                var name = part.Trim();
                Output.ContactSheetView view;
                switch (name)
                {
                    case "front": view = Output.ContactSheetView.Front; break;
                    case "three-quarter": view = Output.ContactSheetView.ThreeQuarter; break;
                    case "": throw new UsageException($"--preview-views '{list}' has an empty view name (known: front, three-quarter)");
                    default: throw new UsageException($"--preview-views: unknown view '{name}' (known: front, three-quarter)");
                }
                if (!views.Contains(view)) views.Add(view);
            }
        }

        public static string Value(IReadOnlyList<string> args, ref int i)
        {
            if (i + 1 >= args.Count || args[i + 1].StartsWith("--", StringComparison.Ordinal))
                throw new UsageException($"{args[i]} needs a value");
            return args[++i];
        }
    }
}
