using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Pipeline;
using UnityEditor;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Batch mode's Unity outputs: with <c>--unity-output Assets/Folder</c> the command line's own
    /// request (<see cref="GenerateCommand.Request"/>: every generate option, --report, --gltf,
    /// --preview, --map, --no-align, --pin-tolerance and --threads included) gets one more sink,
    /// <see cref="UnityAssetSink"/>, which makes the window's Mesh asset with one blendshape per
    /// expression (and, with <c>--prefab</c>, its prefab). <c>--out DIR</c> is optional here.
    /// Existing assets are replaced only with <c>--overwrite</c> (batch mode cannot ask).
    /// </summary>
    public static class BatchUnityOutput
    {
        public const string Usage =
@"Unity outputs (batch mode only), added to the generate options:
  --unity-output Assets/DIR  write Assets/DIR/<target>_ExpressionBasis.asset: the target mesh with
                             one blendshape per expression, as the window's Generate does
  --prefab                   also write Assets/DIR/<target>_ExpressionBasis.prefab (a
                             SkinnedMeshRenderer with the mesh and an ExpressionBasisPlayer)
  --overwrite                replace those assets if they exist (otherwise: exit code 2)
With --unity-output, --out is optional (one OBJ per expression when given); every other generate
option works as on the command line.";

        public sealed class Options
        {
            public string UnityOutput;
            public bool Prefab;
            public bool Overwrite;
            public GenerateOptions Generate;
        }

        /// <summary>True when the tool's arguments ask for Unity outputs.</summary>
        public static bool Requested(IReadOnlyList<string> generateArgs) => generateArgs.Contains("--unity-output");

        /// <summary>Splits ["generate", options...] into the Unity options and the command line's.</summary>
        public static Options Parse(IReadOnlyList<string> generateArgs)
        {
            var o = new Options();
            var rest = new List<string>();
            for (int i = generateArgs.Count > 0 && generateArgs[0] == "generate" ? 1 : 0; i < generateArgs.Count; i++)
            {
                switch (generateArgs[i])
                {
                    case "--unity-output": o.UnityOutput = CommandLine.Value(generateArgs, ref i); break;
                    case "--prefab": o.Prefab = true; break;
                    case "--overwrite": o.Overwrite = true; break;
                    default: rest.Add(generateArgs[i]); break;
                }
            }
            if (!GenerateSettingsValidation.IsUnderAssets(o.UnityOutput))
                throw new UsageException($"--unity-output '{o.UnityOutput}' must be a folder inside the project's Assets folder (for example Assets/ExpressionBasis)");
            o.Generate = CommandLine.ParseGenerate(rest);
            return o;
        }

        /// <summary>The job's request: the command line's for these options, the project's
        /// correspondence cache, and the Unity asset sink after the file outputs.</summary>
        public static GenerateRequest Request(Options o, out UnityAssetSink unity)
        {
            var q = GenerateCommand.Request(o.Generate);
            // As the window: the correspondence is kept in the project's Library folder.
            q.CorrespondenceCache = CorrespondenceCache.ForProject();
            string targetName = Path.GetFileNameWithoutExtension(o.Generate.TargetNeutral);
            var settings = new GenerateSettings
            {
                SourceNeutralPath = q.SourceNeutralFile,
                TargetObjPath = q.TargetObjFile,
                TargetName = targetName,
                OutputFolder = o.UnityOutput.Replace('\\', '/').TrimEnd('/'),
                Pin = q.Transfer.Pin,
                Locality = q.Transfer.Locality,
                Closure = q.Transfer.Closure != null,
                CreatePrefab = o.Prefab,
                AddToScene = false,
            };
            unity = new UnityAssetSink(settings, OutputPlan.For(settings, q.ShapeNames));
            // Before the report, which records the run: the report is an IRunRecordSink and goes last anyway.
            q.Sinks.Add(unity);
            return q;
        }

        /// <summary>Runs the job and writes the assets; returns the exit code (the command line's:
        /// 0 success, 2 usage, 3 bad input, 1 other). Nothing is written on an error found before
        /// the solve, and no existing asset is replaced without --overwrite.</summary>
        public static int Run(IReadOnlyList<string> generateArgs, TextWriter output, TextWriter err, CancellationToken cancel = default)
        {
            try
            {
                var o = Parse(generateArgs);
                var q = Request(o, out var unity);
                var conflicts = unity.Plan.Conflicts(p => AssetDatabase.LoadAssetAtPath<Object>(p) != null);
                if (conflicts.Count > 0 && !o.Overwrite)
                    throw new UsageException("these assets exist (pass --overwrite to replace them): " + string.Join(", ", conflicts));
                var job = new GenerateJob { Log = o.Generate.Quiet ? TextWriter.Null : err, Cancel = cancel };
                var result = job.Run(q);
                foreach (var w in result.Warnings) err.WriteLine("warning: " + w);
                output.WriteLine($"wrote {q.ShapeNames.Count} blendshapes to {unity.Plan.MeshAssetPath}");
                if (unity.Plan.PrefabPath != null) output.WriteLine($"prefab: {unity.Plan.PrefabPath}");
                output.WriteLine(GenerateCommand.Summary(result, o.Generate.OutputFolder));
                return ExitCode.Success;
            }
            catch (Exception e)
            {
                return CommandLine.Report(e, err);
            }
        }
    }
}
