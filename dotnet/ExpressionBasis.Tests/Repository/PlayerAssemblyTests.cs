using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// What a game build gets from the package: only the runtime assembly (ExpressionBasisPlayer and
    /// its weights). The engine-free core (and with it CSparse and Math.NET), the command line and
    /// every editor tool are editor-only assemblies, and nothing a player builds may reference one
    /// (Unity would refuse to compile it for the player). Read from the asmdef files themselves, the
    /// way Unity reads them (Manual: "Assembly Definition File Format").
    /// </summary>
    public class PlayerAssemblyTests
    {
        static string Root()
        {
            for (var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); dir != null; dir = dir.Parent)
                if (File.Exists(Path.Combine(dir.FullName, "ExpressionBasis.sln"))) return dir.FullName;
            Assert.Ignore("repository root not found above the test folder");
            return null;
        }

        static string Package => Path.Combine(Root(), "Packages", "com.expressionbasis.generator");

        sealed class Asmdef
        {
            public string File;
            public string Name;
            public List<string> References = new List<string>();
            public List<string> IncludePlatforms = new List<string>();
            public List<string> ExcludePlatforms = new List<string>();
            public List<string> PrecompiledReferences = new List<string>();
            public bool OverrideReferences;
            public bool NoEngineReferences;
            /// <summary>Built for the editor only: includePlatforms is exactly ["Editor"].</summary>
            public bool EditorOnly => IncludePlatforms.Count == 1 && IncludePlatforms[0] == "Editor";
        }

        static List<string> Strings(JsonElement root, string property) =>
            root.TryGetProperty(property, out var a) ? a.EnumerateArray().Select(e => e.GetString()).ToList() : new List<string>();

        static bool Bool(JsonElement root, string property) =>
            root.TryGetProperty(property, out var b) && b.GetBoolean();

        static Asmdef Read(string file)
        {
            using var doc = JsonDocument.Parse(File.ReadAllText(file));
            var r = doc.RootElement;
            return new Asmdef
            {
                File = file.Substring(Package.Length + 1).Replace('\\', '/'),
                Name = r.GetProperty("name").GetString(),
                References = Strings(r, "references"),
                IncludePlatforms = Strings(r, "includePlatforms"),
                ExcludePlatforms = Strings(r, "excludePlatforms"),
                PrecompiledReferences = Strings(r, "precompiledReferences"),
                OverrideReferences = Bool(r, "overrideReferences"),
                NoEngineReferences = Bool(r, "noEngineReferences"),
            };
        }

        /// <summary>The asmdefs Unity compiles (folders ending in ~ are not imported).</summary>
        static List<Asmdef> All() =>
            Directory.GetFiles(Package, "*.asmdef", SearchOption.AllDirectories)
                .Where(f => !f.Substring(Package.Length).Split(Path.DirectorySeparatorChar).Any(p => p.EndsWith("~", StringComparison.Ordinal)))
                .Select(Read).ToList();

        static Asmdef Named(string name) => All().Single(a => a.Name == name);

        [Test]
        public void CoreAndCommandLineAreEditorOnly()
        {
            Assert.That(Named("ExpressionBasis.Core").IncludePlatforms, Is.EqualTo(new[] { "Editor" }),
                "the core (with CSparse and Math.NET) must not be built into players");
            Assert.That(Named("ExpressionBasis.CommandLine").IncludePlatforms, Is.EqualTo(new[] { "Editor" }));
            Assert.That(Named("ExpressionBasis.Editor").IncludePlatforms, Is.EqualTo(new[] { "Editor" }));
        }

        [Test]
        public void RuntimeAssemblyReferencesNothingButTheEngine()
        {
            var runtime = Named("ExpressionBasis.Runtime");
            Assert.That(runtime.References, Is.Empty, "no package assembly");
            Assert.That(runtime.OverrideReferences, Is.True, "no precompiled DLL picked up automatically");
            Assert.That(runtime.PrecompiledReferences, Is.Empty, "no precompiled DLL");
            Assert.That(runtime.NoEngineReferences, Is.False, "it is a MonoBehaviour");
            Assert.That(runtime.IncludePlatforms, Is.Empty, "built for every player");
        }

        [Test]
        public void NoAssemblyBuiltForPlayersReferencesAnEditorOnlyOne()
        {
            var all = All();
            var editorOnly = new HashSet<string>(all.Where(a => a.EditorOnly).Select(a => a.Name));
            var bad = all.Where(a => !a.EditorOnly)
                .SelectMany(a => a.References.Where(editorOnly.Contains).Select(r => $"{a.File} references {r}"))
                .ToList();
            Assert.That(bad, Is.Empty);
        }

        /// <summary>The namespaces the core declares (ExpressionBasis.Geometry, .Solve, ...).</summary>
        static HashSet<string> CoreNamespaces() =>
            new HashSet<string>(Directory.GetFiles(Path.Combine(Package, "Runtime", "Core"), "*.cs", SearchOption.AllDirectories)
                .SelectMany(f => Regex.Matches(File.ReadAllText(f), @"^\s*namespace\s+([\w.]+)", RegexOptions.Multiline).Select(m => m.Groups[1].Value)));

        [Test]
        public void RuntimeSourcesOutsideTheCoreUseNoneOfIt()
        {
            var core = CoreNamespaces();
            Assert.That(core, Does.Contain("ExpressionBasis.Geometry"), "the scan finds the core's namespaces");
            var runtime = Path.Combine(Package, "Runtime");
            var offenders = new List<string>();
            foreach (var f in Directory.GetFiles(runtime, "*.cs", SearchOption.AllDirectories))
            {
                var rel = f.Substring(runtime.Length + 1).Replace('\\', '/');
                if (rel.StartsWith("Core/", StringComparison.Ordinal)) continue;
                foreach (Match m in Regex.Matches(File.ReadAllText(f), @"^\s*using\s+([\w.]+)\s*;", RegexOptions.Multiline))
                    if (core.Contains(m.Groups[1].Value)) offenders.Add($"Runtime/{rel}: using {m.Groups[1].Value}");
            }
            Assert.That(offenders, Is.Empty, "Runtime/ outside Runtime/Core is the player's; code that needs the core belongs in Editor/");
        }

        [Test]
        public void RuntimeTestsNeedOnlyTheRuntimeAssembly()
        {
            var tests = Named("ExpressionBasis.Runtime.Tests");
            Assert.That(tests.References.Where(r => r.StartsWith("ExpressionBasis.", StringComparison.Ordinal)),
                Is.EqualTo(new[] { "ExpressionBasis.Runtime" }));
        }
    }
}
