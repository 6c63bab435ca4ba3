using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using System.Xml.Linq;
using Microsoft.Extensions.FileSystemGlobbing;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// The little of MSBuild's evaluation that the repository's project files use: properties from
    /// Directory.Build.props and the project (with <c>$(Name)</c> expansion), Compile items
    /// (Include, Exclude, Remove, the SDK's default <c>**/*.cs</c>), ProjectReference and whether it
    /// is a test project. Anything it does not understand (a Condition, an unknown property, an
    /// item function) makes it throw rather than guess, so that a check built on it cannot pass by
    /// misreading a project.
    /// </summary>
    sealed class MsBuildProject
    {
        public string FullPath { get; }
        public string Name => Path.GetFileNameWithoutExtension(FullPath);
        public string Directory => Path.GetDirectoryName(FullPath);
        public bool IsTestProject { get; }
        public IReadOnlyList<string> ProjectReferences { get; }
        /// <summary>Every Include pattern of a Compile item, absolute, for checking that each still matches something.</summary>
        public IReadOnlyList<string> CompileIncludePatterns { get; }

        readonly List<(bool include, string[] patterns, string[] excludes)> compileOps = new List<(bool, string[], string[])>();

        MsBuildProject(string fullPath)
        {
            FullPath = Path.GetFullPath(fullPath);
            var properties = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase)
            {
                ["MSBuildProjectDirectory"] = Directory,
                ["MSBuildProjectFullPath"] = FullPath,
                ["MSBuildProjectName"] = Name,
            };
            var references = new List<string>();
            var includes = new List<string>();
            bool sawTestSdk = false;

            var props = DirectoryBuildProps(Directory);
            if (props != null) Read(props, properties, references, includes, ref sawTestSdk);
            Read(FullPath, properties, references, includes, ref sawTestSdk);

            bool defaults = !IsFalse(properties, "EnableDefaultItems") && !IsFalse(properties, "EnableDefaultCompileItems");
            if (defaults)
                compileOps.Insert(0, (true, new[] { Absolute("**/*.cs", Directory) },
                    new[] { Absolute("bin/**", Directory), Absolute("obj/**", Directory), Absolute("**/.*/**", Directory) }));

            properties.TryGetValue("IsTestProject", out var isTest);
            // Microsoft.NET.Test.Sdk makes a project a test project unless it says otherwise.
            IsTestProject = string.Equals(isTest, "true", StringComparison.OrdinalIgnoreCase)
                || (sawTestSdk && !string.Equals(isTest, "false", StringComparison.OrdinalIgnoreCase));
            ProjectReferences = references;
            CompileIncludePatterns = includes;
        }

        public static MsBuildProject Load(string path) => new MsBuildProject(path);

        /// <summary>The projects a solution file lists (C# projects only).</summary>
        public static List<MsBuildProject> FromSolution(string sln)
        {
            var dir = Path.GetDirectoryName(Path.GetFullPath(sln));
            return Regex.Matches(File.ReadAllText(sln), @"^Project\(""\{[^}]+\}""\)\s*=\s*""[^""]*""\s*,\s*""([^""]+\.csproj)""", RegexOptions.Multiline)
                .Select(m => Load(Path.Combine(dir, m.Groups[1].Value.Replace('\\', '/'))))
                .ToList();
        }

        /// <summary>Whether the project's Compile items, once evaluated, hold <paramref name="file"/>.</summary>
        public bool Compiles(string file)
        {
            file = Path.GetFullPath(file);
            bool inside = false;
            foreach (var (include, patterns, excludes) in compileOps)
            {
                if (!patterns.Any(p => Glob.Matches(p, file))) continue;
                if (include) { if (!excludes.Any(p => Glob.Matches(p, file))) inside = true; }
                else inside = false;
            }
            return inside;
        }

        static string DirectoryBuildProps(string from)
        {
            for (var dir = new DirectoryInfo(from); dir != null; dir = dir.Parent)
            {
                var p = Path.Combine(dir.FullName, "Directory.Build.props");
                if (File.Exists(p)) return p;
            }
            return null;
        }

        static bool IsFalse(Dictionary<string, string> properties, string name) =>
            properties.TryGetValue(name, out var v) && string.Equals(v, "false", StringComparison.OrdinalIgnoreCase);

        void Read(string file, Dictionary<string, string> properties, List<string> references, List<string> includes, ref bool sawTestSdk)
        {
            var here = Path.GetDirectoryName(Path.GetFullPath(file));
            properties["MSBuildThisFileDirectory"] = here + Path.DirectorySeparatorChar;
            var root = XDocument.Load(file).Root;
            if (root.Descendants().Any(e => e.Name.LocalName == "Import" || e.Name.LocalName == "Choose"))
                throw new NotSupportedException($"{file}: Import or Choose elements are not understood by this check");
            foreach (var group in root.Elements())
            {
                if (group.Attribute("Condition") != null) throw new NotSupportedException($"{file}: a conditional {group.Name.LocalName}");
                if (group.Name.LocalName == "PropertyGroup")
                {
                    foreach (var p in group.Elements())
                    {
                        if (p.Attribute("Condition") != null) throw new NotSupportedException($"{file}: conditional property {p.Name.LocalName}");
                        properties[p.Name.LocalName] = Expand(p.Value.Trim(), properties, file, allowUnknown: true);
                    }
                }
                else if (group.Name.LocalName == "ItemGroup")
                {
                    foreach (var item in group.Elements())
                    {
                        if (item.Attribute("Condition") != null) throw new NotSupportedException($"{file}: conditional item {item.Name.LocalName}");
                        string kind = item.Name.LocalName;
                        string include = (string)item.Attribute("Include");
                        if (kind == "PackageReference" && include == "Microsoft.NET.Test.Sdk") sawTestSdk = true;
                        if (kind == "ProjectReference" && include != null)
                            foreach (var r in Split(Expand(include, properties, file)))
                                references.Add(Path.GetFullPath(Absolute(r, here)));
                        if (kind != "Compile") continue;
                        var remove = (string)item.Attribute("Remove");
                        var exclude = (string)item.Attribute("Exclude");
                        if (include != null)
                        {
                            var patterns = Split(Expand(include, properties, file)).Select(p => Absolute(p, here)).ToArray();
                            includes.AddRange(patterns);
                            var excludes = exclude == null ? new string[0]
                                : Split(Expand(exclude, properties, file)).Select(p => Absolute(p, here)).ToArray();
                            compileOps.Add((true, patterns, excludes));
                        }
                        else if (remove != null)
                            compileOps.Add((false, Split(Expand(remove, properties, file)).Select(p => Absolute(p, here)).ToArray(), new string[0]));
                        else if (item.Attribute("Update") == null)
                            throw new NotSupportedException($"{file}: a Compile item with neither Include, Remove nor Update");
                    }
                }
            }
        }

        static IEnumerable<string> Split(string list) =>
            list.Split(';').Select(s => s.Trim()).Where(s => s.Length > 0);

        static string Expand(string value, Dictionary<string, string> properties, string file, bool allowUnknown = false)
        {
            if (value.Contains("@(") || value.Contains("%(") || value.Contains("$([")) throw new NotSupportedException($"{file}: '{value}' uses an item, metadata or property function");
            return Regex.Replace(value, @"\$\(([A-Za-z_][A-Za-z0-9_.-]*)\)", m =>
            {
                if (properties.TryGetValue(m.Groups[1].Value, out var v)) return v;
                // A property the SDK sets later (e.g. $(NoWarn) in NoWarn) may appear in a property's value; never in an item.
                if (allowUnknown) return "";
                throw new NotSupportedException($"{file}: unknown property $({m.Groups[1].Value}) in '{value}'");
            });
        }

        /// <summary>A pattern made absolute against a folder, with '/' as separator.</summary>
        static string Absolute(string pattern, string folder)
        {
            pattern = pattern.Replace('\\', '/');
            return Path.IsPathRooted(pattern) ? pattern : folder.Replace('\\', '/').TrimEnd('/') + "/" + pattern;
        }
    }

    /// <summary>MSBuild-style globs on absolute paths (<c>*</c>, <c>?</c>, <c>**</c>), through Microsoft.Extensions.FileSystemGlobbing.</summary>
    static class Glob
    {
        static readonly Dictionary<string, (string root, Matcher matcher)> cache = new Dictionary<string, (string, Matcher)>();

        public static bool Matches(string absolutePattern, string file)
        {
            file = Path.GetFullPath(file);
            if (absolutePattern.IndexOfAny(new[] { '*', '?' }) < 0)
                return string.Equals(Path.GetFullPath(absolutePattern), file, StringComparison.Ordinal);
            if (!cache.TryGetValue(absolutePattern, out var entry))
            {
                var segments = absolutePattern.Split('/');
                int first = Array.FindIndex(segments, s => s.IndexOfAny(new[] { '*', '?' }) >= 0);
                var root = Path.GetFullPath(string.Join("/", segments.Take(first)) + "/");
                var matcher = new Matcher(StringComparison.Ordinal);
                matcher.AddInclude(string.Join("/", segments.Skip(first)));
                entry = (root, matcher);
                cache[absolutePattern] = entry;
            }
            if (!file.StartsWith(entry.root, StringComparison.Ordinal)) return false;
            return entry.matcher.Match(entry.root, new[] { file }).HasMatches;
        }
    }
}
