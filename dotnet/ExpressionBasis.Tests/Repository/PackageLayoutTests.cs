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

        static string Sha256(string file)
        {
            using (var sha = System.Security.Cryptography.SHA256.Create())
            using (var stream = File.OpenRead(file))
                return BitConverter.ToString(sha.ComputeHash(stream)).Replace("-", "").ToLowerInvariant();
        }
    }
}
