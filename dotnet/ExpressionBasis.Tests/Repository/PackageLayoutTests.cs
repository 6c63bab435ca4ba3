using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// Checks of the repository that only make sense outside Unity (so they live beside the test
    /// project, not in the package): every package file and folder has a .meta with a unique GUID
    /// (Unity ignores files without one in a git or registry install), and the package has the
    /// layout Unity's manual prescribes.
    /// </summary>
    public class PackageLayoutTests
    {
        static string Root() => RepositoryPaths.Root;

        static string Package => RepositoryPaths.Package;

        /// <summary>Files and folders Unity imports: everything except names ending in ~ (and what is in them) and dot-files.</summary>
        static IEnumerable<string> Assets(string folder)
        {
            foreach (var d in Directory.GetDirectories(folder).OrderBy(d => d, StringComparer.Ordinal))
            {
                var name = Path.GetFileName(d);
                if (name.EndsWith("~", StringComparison.Ordinal) || name.StartsWith(".", StringComparison.Ordinal)) continue;
                if (name == "bin" || name == "obj") continue;
                yield return d;
                foreach (var inner in Assets(d)) yield return inner;
            }
            foreach (var f in Directory.GetFiles(folder).OrderBy(f => f, StringComparer.Ordinal))
            {
                var name = Path.GetFileName(f);
                if (name.EndsWith(".meta", StringComparison.Ordinal) || name.StartsWith(".", StringComparison.Ordinal)) continue;
                yield return f;
            }
        }

        [Test]
        public void EveryPackageFileAndFolderHasAMetaWithAUniqueGuid()
        {
            var missing = new List<string>();
            var guids = new Dictionary<string, string>();
            var duplicates = new List<string>();
            foreach (var asset in Assets(Package))
            {
                var meta = asset + ".meta";
                if (!File.Exists(meta)) { missing.Add(asset.Substring(Root().Length + 1)); continue; }
                var m = Regex.Match(File.ReadAllText(meta), @"^guid: ([0-9a-f]{32})\s*$", RegexOptions.Multiline);
                Assert.That(m.Success, Is.True, $"{meta}: no 32-hex-digit guid");
                if (guids.TryGetValue(m.Groups[1].Value, out var other)) duplicates.Add($"{meta} and {other}");
                else guids[m.Groups[1].Value] = meta;
                bool folder = Directory.Exists(asset);
                Assert.That(File.ReadAllText(meta).Contains("folderAsset: yes"), Is.EqualTo(folder), $"{meta}: folderAsset must say whether it is a folder");
            }
            Assert.That(missing, Is.Empty, "files without .meta (run tools/write-metas.py)");
            Assert.That(duplicates, Is.Empty, "duplicate GUIDs");
        }

        [Test]
        public void NoMetaIsLeftWithoutItsAsset()
        {
            var orphans = Directory.GetFiles(Package, "*.meta", SearchOption.AllDirectories)
                .Where(m => !m.Contains("~" + Path.DirectorySeparatorChar))
                .Where(m => !File.Exists(m.Substring(0, m.Length - 5)) && !Directory.Exists(m.Substring(0, m.Length - 5)))
                .ToList();
            Assert.That(orphans, Is.Empty);
        }

        [Test]
        public void PackageHasTheLayoutUnityExpects()
        {
            foreach (var name in new[] { "package.json", "README.md", "CHANGELOG.md", "LICENSE.md", "Third Party Notices.md" })
                Assert.That(File.Exists(Path.Combine(Package, name)), Is.True, name);
            foreach (var name in new[] { "Runtime", "Editor", "Tests/Runtime", "Tests/Editor", "Documentation~", "Samples~" })
                Assert.That(Directory.Exists(Path.Combine(Package, name)), Is.True, name);
            var json = File.ReadAllText(Path.Combine(Package, "package.json"));
            Assert.That(json, Does.Contain("\"name\": \"com.expressionbasis.generator\""));
            var core = File.ReadAllText(Path.Combine(Package, "Runtime", "Core", "ExpressionBasis.Core.asmdef"));
            Assert.That(core, Does.Contain("\"noEngineReferences\": true"));
            var manifest = File.ReadAllText(Path.Combine(Root(), "Packages", "manifest.json"));
            Assert.That(manifest, Does.Contain("\"testables\"").And.Contain("com.expressionbasis.generator"));
        }

        [Test]
        public void CoreSourcesNeverMentionUnityEngine()
        {
            var offenders = Directory.GetFiles(Path.Combine(Package, "Runtime", "Core"), "*.cs", SearchOption.AllDirectories)
                .Where(f => Regex.IsMatch(File.ReadAllText(f), @"\busing\s+Unity(Engine|Editor)\b|\bUnityEngine\."))
                .ToList();
            Assert.That(offenders, Is.Empty);
        }

        [Test]
        public void ShippedCSparseIsTheNuGetBuild()
        {
            // Runtime/Plugins/CSparse.dll must be the unmodified netstandard2.0 build of the version
            // the .NET projects use (LGPL-2.1: shipped unmodified, named in Third Party Notices):
            // the same name and version, and the same bytes as the restored NuGet package's DLL.
            var shipped = Path.Combine(Package, "Runtime", "Plugins", "CSparse.dll");
            var used = typeof(CSparse.Double.Factorization.SparseCholesky).Assembly.GetName().Version;
            var name = System.Reflection.AssemblyName.GetAssemblyName(shipped);
            Assert.That(name.Name, Is.EqualTo("CSparse"));
            Assert.That(name.Version, Is.EqualTo(used));

            var folder = typeof(PackageLayoutTests).Assembly.GetCustomAttributes(typeof(System.Reflection.AssemblyMetadataAttribute), false)
                .Cast<System.Reflection.AssemblyMetadataAttribute>()
                .SingleOrDefault(a => a.Key == "CSparsePackageFolder")?.Value;
            Assert.That(folder, Is.Not.Null.And.Not.Empty, "the test project's build did not record $(PkgCSparse)");
            var nuget = Path.Combine(folder, "lib", "netstandard2.0", "CSparse.dll");
            Assert.That(File.Exists(nuget), Is.True, nuget);
            Assert.That(Sha256(shipped), Is.EqualTo(Sha256(nuget)), $"{shipped} differs from {nuget}");
        }

        [Test]
        public void ShippedCSparseCarriesItsLicenceAndSource()
        {
            // LGPL-2.1 §1/§4: the licence's text goes with the library, and so does where its
            // source is. The text is the LICENSE file of CSparse.NET at v4.3.0, unchanged.
            var plugins = Path.Combine(Package, "Runtime", "Plugins");
            var licence = Path.Combine(plugins, "CSparse.LICENSE.txt");
            Assert.That(File.Exists(licence), Is.True, licence);
            var text = File.ReadAllText(licence);
            Assert.That(text, Does.StartWith("                  GNU LESSER GENERAL PUBLIC LICENSE\n                       Version 2.1, February 1999"));
            Assert.That(Sha256(licence), Is.EqualTo("5525fbd0911b8dcbdc6f0c081ac27fd55b75d6d261c62fa05b9bdc0b72b481f6"),
                "the LGPL-2.1 text as CSparse.NET ships it, byte for byte");

            // The DLL names the commit it was built from (SourceLink's informational version); the notices must name the same.
            var product = System.Diagnostics.FileVersionInfo.GetVersionInfo(Path.Combine(plugins, "CSparse.dll")).ProductVersion;
            var commit = Regex.Match(product ?? "", @"^\d+\.\d+\.\d+\+([0-9a-f]{40})$");
            Assert.That(commit.Success, Is.True, $"informational version '{product}'");
            var notices = File.ReadAllText(Path.Combine(Package, "Third Party Notices.md"));
            Assert.That(notices, Does.Contain("https://github.com/wo80/CSparse.NET").And.Contain(commit.Groups[1].Value)
                .And.Contain("Runtime/Plugins/CSparse.LICENSE.txt"));
            Assert.That(notices, Does.Contain("Copyright (c) 2002-2022 Math.NET"), "Math.NET Numerics' MIT notice");

            // package.json's licence is an SPDX expression covering both, not MIT alone.
            var json = File.ReadAllText(Path.Combine(Package, "package.json"));
            var license = Regex.Match(json, @"""license""\s*:\s*""([^""]*)""");
            Assert.That(license.Success, Is.True, "package.json has a license");
            Assert.That(license.Groups[1].Value, Is.EqualTo("MIT AND LGPL-2.1-only"));
        }

        [Test]
        public void ShippedCSparseIsEditorOnly()
        {
            // The core (and so CSparse) runs in the Editor only: the DLL must never be copied into
            // a player. In the PluginImporter's platformData, "Any Platform" is off, the Editor on
            // and every other platform off; the "Any" exclusions keep players out even if someone
            // turns "Any Platform" back on.
            var meta = File.ReadAllText(Path.Combine(Package, "Runtime", "Plugins", "CSparse.dll.meta")).Replace("\r\n", "\n");
            Assert.That(meta, Does.Contain("\nPluginImporter:\n"));
            var data = meta.Substring(meta.IndexOf("  platformData:\n", StringComparison.Ordinal));
            data = data.Substring(0, data.IndexOf("\n  userData:", StringComparison.Ordinal));
            var entries = Regex.Matches(data, @"  - first:\n      (?<key>[^\n]*)\n    second:\n      enabled: (?<enabled>[01])\n      settings:(?<settings> \{\}|(\n        [^\n]*)+)")
                .Cast<Match>()
                .ToDictionary(m => m.Groups["key"].Value.Trim(), m => (enabled: m.Groups["enabled"].Value == "1", settings: m.Groups["settings"].Value));
            Assert.That(Regex.Matches(data, "  - first:").Count, Is.EqualTo(entries.Count), "every platformData entry parsed");
            Assert.That(entries.ContainsKey("Any:") && !entries["Any:"].enabled, Is.True, "Any Platform disabled");
            Assert.That(entries.ContainsKey("Editor: Editor") && entries["Editor: Editor"].enabled, Is.True, "Editor enabled");
            var players = entries.Where(e => e.Key != "Editor: Editor" && e.Value.enabled).Select(e => e.Key).ToList();
            Assert.That(players, Is.Empty, "platforms other than the Editor that include the DLL");
            if (entries.TryGetValue(": Any", out var any))
            {
                var excludes = Regex.Matches(any.settings, @"Exclude (?<platform>[^:]+): (?<value>[01])").Cast<Match>()
                    .ToDictionary(m => m.Groups["platform"].Value, m => m.Groups["value"].Value == "1");
                Assert.That(excludes.TryGetValue("Editor", out var editor) && !editor, Is.True, "the Editor is not excluded");
                Assert.That(excludes.Where(e => e.Key != "Editor" && !e.Value).Select(e => e.Key), Is.Empty, "players not excluded");
            }
        }

        static string Sha256(string file)
        {
            using (var sha = System.Security.Cryptography.SHA256.Create())
            using (var stream = File.OpenRead(file))
                return BitConverter.ToString(sha.ComputeHash(stream)).Replace("-", "").ToLowerInvariant();
        }
    }
}
