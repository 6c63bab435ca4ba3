using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// Runs every `expression-basis …` command of the ARKit walkthrough
    /// (Documentation~/walkthrough-arkit.md), in order, on the ICT Face Model, so the page cannot
    /// rot: each must exit 0 and leave the files it names, and the whole run must give the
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

        [Test]
        public void ThePageHasTheStepsAndSaysSuggestMarkersOnlyInProse()
        {
            var commands = Commands(File.ReadAllText(Page));
            Assert.That(commands.Select(c => Split(c)[1]), Is.EqualTo(new[] { "example-character", "generate", "correspond", "generate", "generate" }));
            Assert.That(commands.Any(c => c.Contains("suggest-markers")), Is.False, "suggest-markers is described, not run");
            foreach (var image in Regex.Matches(File.ReadAllText(Page), @"\]\((images/[^)]+)\)").Cast<Match>().Select(m => m.Groups[1].Value))
                Assert.That(File.Exists(Path.Combine(RepositoryPaths.Package, "Documentation~", image)), image);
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
                    int code = CommandLine.Run(args, output, error);
                    Assert.That(code, Is.EqualTo(ExitCode.Success), line + "\n" + error);
                    Assert.That(error.ToString(), Does.Not.Contain("error:"), line);
                    for (int i = 0; i + 1 < args.Length; i++)
                        if (new[] { "--out", "--report", "--gltf", "--preview", "--map" }.Contains(args[i]))
                            Assert.That(File.Exists(args[i + 1]) || Directory.Exists(args[i + 1]), $"{line}: {args[i]} {args[i + 1]} exists");
                }
                var shapes = Directory.GetFiles(Path.Combine(mine, "shapes"), "*.obj");
                Assert.That(shapes.Length, Is.EqualTo(53), "the 53 ARKit-named expressions");
                var character = ObjMesh.Read(Path.Combine(mine, "character.obj"));
                var blink = ObjMesh.Read(Path.Combine(mine, "shapes", "eyeBlink_L.obj"));
                var jaw = ObjMesh.Read(Path.Combine(mine, "shapes", "jawOpen.obj"));
                double diagonal = Geometry.Bounds.Diagonal(character.Positions);
                double Moved(ObjMesh m) => m.Positions.Zip(character.Positions, (a, b) => (a - b).Length).Max();
                Assert.That(Moved(jaw), Is.GreaterThan(0.03 * diagonal), "jawOpen opens the character's mouth");
                Assert.That(Moved(blink), Is.GreaterThan(0.005 * diagonal), "eyeBlink_L moves the lid");
                Assert.That(File.ReadAllText(Path.Combine(mine, "character.gltf")), Does.Contain("\"eyeBlink_L\""));
            }
        }
    }
}
