using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// Runs every `expression-basis …` command of the ARKit walkthrough
    /// (Documentation~/walkthrough-arkit.md), in order, on the ICT Face Model, so the page cannot
    /// rot: each must exit 0 and leave the files it names, the suggested markers must be a
    /// marker file with a pair for each of the 68 landmarks, and the whole run must give the
    /// character all 53 ARKit-named expressions.
    /// </summary>
    public class WalkthroughTests
    {
        static string Page => Path.Combine(RepositoryPaths.Package, "Documentation~", "walkthrough-arkit.md");

        /// <summary>The commands of the page's fenced blocks, one a line, in order.</summary>
        public static List<string> Commands(string markdown)
        {
            var commands = new List<string>();
            bool fenced = false;
            foreach (var raw in markdown.Split('\n'))
            {
                var line = raw.TrimEnd('\r');
                if (line.TrimStart().StartsWith("```", StringComparison.Ordinal)) { fenced = !fenced; continue; }
                if (fenced && line.StartsWith("expression-basis ", StringComparison.Ordinal)) commands.Add(line);
            }
            return commands;
        }

        /// <summary>A command line split as a POSIX shell would for these lines: on spaces, with
        /// single quotes keeping a glob whole (the page quotes globs so the program expands them).</summary>
        public static List<string> Split(string line)
        {
            var words = new List<string>();
            var word = new StringBuilder();
            bool quoted = false, any = false;
            foreach (char c in line)
            {
                if (c == '\'') { quoted = !quoted; any = true; continue; }
                if (c == ' ' && !quoted)
                {
                    if (any) words.Add(word.ToString());
                    word.Clear();
                    any = false;
                    continue;
                }
                word.Append(c);
                any = true;
            }
            Assert.That(quoted, Is.False, "unbalanced quote in: " + line);
            if (any) words.Add(word.ToString());
            return words;
        }

        /// <summary>"A few hundred KB at most" for each picture (issue 11), so the page stays light.</summary>
        const long MaxPictureBytes = 400 * 1024;

        [Test]
        public void ThePageHasTheStepsInOrderAndAPictureAtEachStep()
        {
            var page = File.ReadAllText(Page);
            var commands = Commands(page);
            Assert.That(commands.Select(c => Split(c)[1]), Is.EqualTo(new[] { "example-character", "landmarks", "suggest-markers", "generate", "generate", "correspond", "generate", "generate", "gltf-preview" }));
            foreach (var image in Regex.Matches(page, @"\]\((images/[^)]+)\)").Cast<Match>().Select(m => m.Groups[1].Value))
            {
                var file = Path.Combine(RepositoryPaths.Package, "Documentation~", image);
                Assert.That(File.Exists(file), image);
                Assert.That(new FileInfo(file).Length, Is.LessThanOrEqualTo(MaxPictureBytes), image + " is small");
            }
            // Each numbered step shows a picture (step 6's is the glTF as an independent reader reads it).
            var steps = Regex.Split(page, @"^## (?=\d+\. )", RegexOptions.Multiline).Skip(1).ToList();
            Assert.That(steps.Count, Is.EqualTo(7), "seven steps");
            foreach (var step in steps)
            {
                string title = step.Split('\n')[0].Trim();
                Assert.That(step, Does.Match(@"!\[[^\]]+\]\(images/"), title + " has a picture");
            }
        }

        [Test]
        public void EveryCommandRunsOnTheIctFaceModel()
        {
            var ict = SharedData.IctOrIgnore();
            using (var temp = new TempFolder())
            {
                var mine = Path.Combine(temp.Path, "my-character");
                foreach (var line in Commands(File.ReadAllText(Page)))
                {
                    var args = Split(line).Skip(1).Select(a => a
                        .Replace("ict-facekit", ict)
                        .Replace("my-character", mine)).ToArray();
                    var output = new StringWriter();
                    var error = new StringWriter();
                    int code = global::ExpressionBasis.Cli.Program.Run(args, output, error);
                    Assert.That(code, Is.EqualTo(ExitCode.Success), line + "\n" + error);
                    Assert.That(error.ToString(), Does.Not.Contain("error:"), line);
                    for (int i = 0; i + 1 < args.Length; i++)
                        if (new[] { "--out", "--report", "--gltf", "--preview", "--map" }.Contains(args[i]))
                            Assert.That(File.Exists(args[i + 1]) || Directory.Exists(args[i + 1]), $"{line}: {args[i]} {args[i + 1]} exists");
                }
                AssertTheSuggestedMarkersFit(mine);
                var shapes = Directory.GetFiles(Path.Combine(mine, "shapes"), "*.obj");
                Assert.That(shapes.Length, Is.EqualTo(53), "the 53 ARKit-named expressions");
                var character = ObjMesh.Read(Path.Combine(mine, "character.obj"));
                var blink = ObjMesh.Read(Path.Combine(mine, "shapes", "eyeBlink_L.obj"));
                var jaw = ObjMesh.Read(Path.Combine(mine, "shapes", "jawOpen.obj"));
                double diagonal = Geometry.Bounds.Diagonal(character.Positions);
                double Moved(ObjMesh m) => m.Positions.Zip(character.Positions, (a, b) => (a - b).Length).Max();
                Assert.That(Moved(jaw), Is.GreaterThan(0.03 * diagonal), "jawOpen opens the character's mouth");
                var jawThroughSuggested = ObjMesh.Read(Path.Combine(mine, "try-suggested", "jawOpen.obj"));
                Assert.That(Moved(jawThroughSuggested), Is.GreaterThan(0.03 * diagonal), "through the suggested markers too");
                Assert.That(Moved(blink), Is.GreaterThan(0.005 * diagonal), "eyeBlink_L moves the lid");
                // What step 6 imports: one morph target per expression, named as the template's files.
                using (var gltf = System.Text.Json.JsonDocument.Parse(File.ReadAllText(Path.Combine(mine, "character.gltf"))))
                {
                    var mesh = gltf.RootElement.GetProperty("meshes")[0];
                    Assert.That(mesh.GetProperty("primitives")[0].GetProperty("targets").GetArrayLength(), Is.EqualTo(53));
                    Assert.That(mesh.GetProperty("extras").GetProperty("targetNames").EnumerateArray().Select(n => n.GetString()),
                        Is.EquivalentTo(shapes.Select(Path.GetFileNameWithoutExtension)));
                }
            }
        }

        /// <summary>The page's suggest-markers output is a marker file a later command reads: a
        /// named pair for each of the 68 landmarks, from the landmark's vertex to one of the
        /// character's; and since the stand-in's markers.json holds the true landmarks, the
        /// suggestions must lie near them (issue 9's median bound, 1% of the character's diagonal).</summary>
        static void AssertTheSuggestedMarkersFit(string mine)
        {
            var landmarks = LandmarkSet.Read(Path.Combine(mine, "landmarks.json"));
            var suggested = MarkerSet.Read(Path.Combine(mine, "suggested-markers.json"));
            var truth = MarkerSet.Read(Path.Combine(mine, "markers.json"));
            var character = ObjMesh.Read(Path.Combine(mine, "character.obj"));
            Assert.That(landmarks.Landmarks.Count, Is.EqualTo(68));
            Assert.That(suggested.Pairs.Count, Is.EqualTo(68), "a suggested pair for each landmark");
            Assert.That(suggested.Pairs.Select(p => p.Source), Is.EquivalentTo(landmarks.Landmarks.Select(l => l.Vertex)));
            Assert.That(suggested.Pairs.Select(p => p.Name), Is.EquivalentTo(landmarks.Landmarks.Select(l => l.Name)));
            Assert.That(suggested.Pairs.All(p => p.Target >= 0 && p.Target < character.Positions.Length), "targets are character vertices");
            Assert.That(suggested.Pairs.All(p => p.Confidence >= 0 && p.Confidence <= 1), "each has a confidence 0-1");
            var trueTarget = truth.Pairs.ToDictionary(p => p.Source, p => p.Target);
            var misses = suggested.Pairs.Select(p => (character.Positions[p.Target] - character.Positions[trueTarget[p.Source]]).Length).OrderBy(d => d).ToList();
            double diagonal = Geometry.Bounds.Diagonal(character.Positions);
            Assert.That(misses[misses.Count / 2], Is.LessThan(0.01 * diagonal), "median suggested marker near the true landmark");
        }
    }
}
