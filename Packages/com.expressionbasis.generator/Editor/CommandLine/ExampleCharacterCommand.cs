using System.Collections.Generic;
using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;

namespace ExpressionBasis.Pipeline
{
    /// <summary>
    /// `expression-basis example-character --ict DIR --out DIR`: a stand-in for a user's own
    /// character, made from the ICT Face Model, for the walkthrough and the README: the ICT face
    /// (vertices 0–9408) as another person (a seeded mix of its identity modes), with its quads
    /// split the other way and its vertices renumbered, so that nothing but the shape is shared
    /// with the template; and the 68 ICT landmarks as markers onto it, as a user would place them.
    /// </summary>
    public static class ExampleCharacterCommand
    {
        public const string Usage =
@"usage: expression-basis example-character --ict DIR --out DIR

Writes a character of other topology and proportions made from the ICT Face Model in DIR (its
face as a seeded other person, re-tessellated and renumbered) to OUT/character.obj, and the 68
ICT landmarks as correspondence markers from generic_neutral_mesh.obj onto it to OUT/markers.json.
A stand-in for your own character in the walkthrough (Documentation~/walkthrough-arkit.md).";

        public const string CharacterFile = "character.obj", MarkersFile = "markers.json";

        public static int Run(IReadOnlyList<string> args, TextWriter output)
        {
            string ict = null, outFolder = null;
            for (int i = 0; i < args.Count; i++)
            {
                switch (args[i])
                {
                    case "--ict": ict = CommandLine.Value(args, ref i); break;
                    case "--out": outFolder = CommandLine.Value(args, ref i); break;
                    default: throw new UsageException($"unknown option '{args[i]}' for example-character (see `expression-basis example-character --help`)");
                }
            }
            if (ict == null || outFolder == null) throw new UsageException("example-character needs --ict and --out\n\n" + Usage);
            foreach (var name in new[] { "generic_neutral_mesh.obj", "identity009.obj", "vertex_indices.json" })
                if (!File.Exists(Path.Combine(ict, name)))
                    throw new UsageException($"{ict}: no {name}: not the ICT Face Model folder");
            var person = IctTarget.Build(ict);
            var face = IctFace.Extract(person, "character");
            var character = IctFace.Retessellate(face, 7, out var permutation);
            var markers = IctFace.Landmarks(ict, permutation);
            var characterPath = Path.Combine(outFolder, CharacterFile);
            var markersPath = Path.Combine(outFolder, MarkersFile);
            AtomicFile.WriteAllText(characterPath, MeshToString.Write(character, character.Positions));
            AtomicFile.WriteAllText(markersPath, markers.ToJson());
            output.WriteLine($"character ({character.VertexCount} vertices, {character.TriangleCount} triangles): {Path.GetFullPath(characterPath)}");
            output.WriteLine($"markers ({markers.Pairs.Count} pairs, generic_neutral_mesh.obj → character): {Path.GetFullPath(markersPath)}");
            return ExitCode.Success;
        }
    }
}
