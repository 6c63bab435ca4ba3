using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Pipeline;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Batch mode's Unity outputs: with <c>--unity-output Assets/Folder</c> the transfer goes
    /// through the window's own <see cref="TransferRunner"/> and <see cref="OutputWriter"/>, so the
    /// result is the same Mesh asset with one blendshape per expression (and, with
    /// <c>--prefab</c>, the same prefab) that Generate makes. The other options are the command
    /// line's (parsed by the core's <see cref="CommandLine.ParseGenerate"/>); <c>--out DIR</c>, when
    /// given, also writes one OBJ per expression there. Existing assets are replaced only with
    /// <c>--overwrite</c> (batch mode cannot ask).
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
With --unity-output, --out is optional (one OBJ per expression when given); --report, --gltf,
--preview, --map, --no-align, --pin-tolerance and --threads are the command line's alone.";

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
            var g = o.Generate = CommandLine.ParseGenerate(rest);
            if (g.SourceNeutral == null) throw new UsageException("--source-neutral is required");
            if (g.SourceShapes.Count == 0) throw new UsageException("--source-shapes is required");
            if (g.TargetNeutral == null) throw new UsageException("--target-neutral is required");
            var unsupported = new List<string>();
            if (g.ReportPath != null) unsupported.Add("--report");
            if (g.GltfPath != null) unsupported.Add("--gltf");
            if (g.PreviewPath != null) unsupported.Add("--preview");
            if (g.MapPath != null) unsupported.Add("--map");
            if (!g.Align) unsupported.Add("--no-align");
            if (g.PinTolerance != new GenerateOptions().PinTolerance) unsupported.Add("--pin-tolerance");
            if (g.Threads != 0) unsupported.Add("--threads");
            if (unsupported.Count > 0)
                throw new UsageException($"{string.Join(", ", unsupported)}: not with --unity-output (run without it for the command line's outputs)");
            return o;
        }

        /// <summary>The window's request for these options (OBJ target, marker file, optional OBJs).</summary>
        public static TransferRequest Request(Options o)
        {
            var g = o.Generate;
            var shapes = ShapePaths.Expand(g.SourceShapes);
            var q = new TransferRequest
            {
                SourceNeutralFile = Path.GetFullPath(g.SourceNeutral),
                ShapeFiles = shapes.Select(Path.GetFullPath).ToList(),
                ShapeNames = shapes.Select(ShapePaths.ShapeName).ToList(),
                TargetObjFile = Path.GetFullPath(g.TargetNeutral),
                TargetName = Path.GetFileNameWithoutExtension(g.TargetNeutral),
                Markers = g.MarkersPath != null ? MarkerSet.Read(g.MarkersPath) : null,
                MarkersName = g.MarkersPath ?? "correspondence markers",
                Pin = g.Pin,
            };
            var dup = new ShapeList(q.ShapeNames.Select(n => new ShapeEntry { Name = n }).ToList()).DuplicateNames();
            if (dup.Count > 0) throw new InputException($"two source expressions are named '{dup[0]}': blendshape names must be unique");
            if (g.OutputFolder != null)
            {
                foreach (var n in q.ShapeNames) q.ObjOutputFiles.Add(Path.GetFullPath(Path.Combine(g.OutputFolder, n + ".obj")));
            }
            return q;
        }

        public static GenerateSettings Settings(Options o, TransferRequest q) => new GenerateSettings
        {
            SourceNeutralPath = q.SourceNeutralFile,
            TargetObjPath = q.TargetObjFile,
            TargetName = q.TargetName,
            OutputFolder = o.UnityOutput.Replace('\\', '/').TrimEnd('/'),
            Pin = q.Pin,
            CreatePrefab = o.Prefab,
            AddToScene = false,
        };

        /// <summary>Runs the transfer and writes the assets; returns the exit code (the command
        /// line's: 0 success, 2 usage, 3 bad input, 1 other). Nothing is written on an error
        /// found before the solve, and no existing asset is replaced without --overwrite.</summary>
        public static int Run(IReadOnlyList<string> generateArgs, TextWriter output, TextWriter err)
        {
            try
            {
                var o = Parse(generateArgs);
                var q = Request(o);
                // As the window: the correspondence is kept in the project's Library folder.
                q.CorrespondenceCache = CorrespondenceCache.ForProject();
                var s = Settings(o, q);
                var plan = OutputPlan.For(s, q.ShapeNames);
                var conflicts = plan.Conflicts(p => AssetDatabase.LoadAssetAtPath<Object>(p) != null);
                if (conflicts.Count > 0 && !o.Overwrite)
                    throw new UsageException("these assets exist (pass --overwrite to replace them): " + string.Join(", ", conflicts));
                string lastPhase = null;
                var runner = new TransferRunner();
                if (!o.Generate.Quiet)
                    runner.Progress = (phase, f) => { if (phase != lastPhase) { lastPhase = phase; err.WriteLine(phase); } };
                var outcome = runner.Run(q, CancellationToken.None);
                var mesh = OutputWriter.BuildMesh(outcome, q.ShapeNames, q.TargetName + " Expression Basis");
                OutputWriter.Save(mesh, s, plan);
                output.WriteLine($"wrote {q.ShapeNames.Count} blendshapes to {plan.MeshAssetPath}");
                if (plan.PrefabPath != null) output.WriteLine($"prefab: {plan.PrefabPath}");
                if (q.ObjOutputFiles.Count > 0) output.WriteLine($"wrote {q.ObjOutputFiles.Count} expressions to {Path.GetFullPath(o.Generate.OutputFolder)}");
                return ExitCode.Success;
            }
            catch (Exception e)
            {
                return CommandLine.Report(e, err);
            }
        }
    }
}
