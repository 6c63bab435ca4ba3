using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Output;
using ExpressionBasis.Pipeline;
using SharpGLTF.Schema2;
using SharpGLTF.Validation;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// `expression-basis gltf-preview FILE.gltf --out P.png [--shapes a,b,…]`: what an importer
    /// reads from a glTF file. The file is loaded by SharpGLTF, an independent glTF reader, with
    /// strict validation (not by our writer's code), and each named morph target is drawn at
    /// weight 1 in a labelled contact sheet: the shapes Blender, three.js or a Unity importer get.
    /// CLI only: SharpGLTF is a .NET library the Unity package does not carry.
    /// </summary>
    public static class GltfPreview
    {
        public const string Usage =
@"usage: expression-basis gltf-preview FILE.gltf --out P.png [--shapes NAME,NAME,...]

Loads FILE.gltf with SharpGLTF (an independent reader, strict validation) and draws its first
mesh at rest and with each morph target at weight 1 (all of them, or those --shapes names, in
that order), labelled with the names in mesh.extras.targetNames: what an importer reads.";

        public static int Run(IReadOnlyList<string> args, TextWriter output, TextWriter err)
        {
            try
            {
                if (args.Count == 1 && (args[0] == "--help" || args[0] == "-h")) { output.WriteLine(Usage); return 0; }
                string file = null, outPath = null;
                List<string> wanted = null;
                for (int i = 0; i < args.Count; i++)
                {
                    switch (args[i])
                    {
                        case "--out": outPath = Next(args, ref i); break;
                        case "--shapes": wanted = Next(args, ref i).Split(',').Select(s => s.Trim()).Where(s => s.Length > 0).ToList(); break;
                        default:
                            if (args[i].StartsWith("-", StringComparison.Ordinal) || file != null) throw new UsageException($"unknown argument '{args[i]}'\n{Usage}");
                            file = args[i];
                            break;
                    }
                }
                if (file == null || outPath == null) throw new UsageException("gltf-preview needs FILE.gltf and --out P.png\n" + Usage);
                if (!File.Exists(file)) throw new UsageException($"{file}: no such file");
                OutputGuard.Check(null, new[] { outPath }, new[] { file }, message => new UsageException(message));

                ModelRoot model;
                try { model = ModelRoot.Load(file, new ReadSettings { Validation = ValidationMode.Strict }); }
                catch (Exception e) when (!(e is OutOfMemoryException)) { throw new UsageException($"{file}: not a valid glTF file: {e.Message}"); }
                if (model.LogicalMeshes.Count == 0) throw new UsageException($"{file}: no mesh");
                var mesh = model.LogicalMeshes[0];
                var names = mesh.Extras?["targetNames"]?.AsArray().Select(n => (string)n).ToList() ?? new List<string>();

                // All primitives as one mesh, and each morph target's positions.
                var positions = new List<Vec3>();
                var triangles = new List<int>();
                var targets = new List<List<Vec3>>();
                foreach (var primitive in mesh.Primitives)
                {
                    int offset = positions.Count;
                    var p = primitive.GetVertexAccessor("POSITION").AsVector3Array();
                    foreach (var v in p) positions.Add(new Vec3(v.X, v.Y, v.Z));
                    foreach (var (a, b, c) in primitive.GetTriangleIndices()) { triangles.Add(offset + a); triangles.Add(offset + b); triangles.Add(offset + c); }
                    for (int t = 0; t < primitive.MorphTargetsCount; t++)
                    {
                        if (targets.Count <= t) targets.Add(new List<Vec3>());
                        var delta = primitive.GetMorphTargetAccessors(t)["POSITION"].AsVector3Array();
                        for (int i = 0; i < delta.Count; i++) targets[t].Add(positions[offset + i] + new Vec3(delta[i].X, delta[i].Y, delta[i].Z));
                    }
                }
                if (names.Count != targets.Count) throw new UsageException($"{file}: {targets.Count} morph targets but {names.Count} names in mesh.extras.targetNames");
                var order = wanted ?? names;
                var row = new ContactSheet.Row { Label = "glTF", Triangles = triangles.ToArray() };
                row.Frames.Add(positions.ToArray());
                foreach (var name in order)
                {
                    int k = names.IndexOf(name);
                    if (k < 0) throw new UsageException($"{file}: no morph target named '{name}' (it has {string.Join(", ", names.Take(8))}{(names.Count > 8 ? ", …" : "")})");
                    row.Frames.Add(targets[k].ToArray());
                }
                var labels = new List<string> { "rest" };
                labels.AddRange(order);
                AtomicFile.WriteBytes(outPath, ContactSheet.Render(new[] { row }, labels));
                output.WriteLine($"{file}: {positions.Count} vertices, {triangles.Count / 3} triangles, {targets.Count} morph targets as SharpGLTF reads them; drew {order.Count} to {Path.GetFullPath(outPath)}");
                return ExitCode.Success;
            }
            catch (Exception e)
            {
                return CommandLine.Report(e, err);
            }
        }

        static string Next(IReadOnlyList<string> args, ref int i)
        {
            if (i + 1 >= args.Count) throw new UsageException($"{args[i]} needs a value");
            return args[++i];
        }
    }
}
