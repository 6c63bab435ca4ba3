using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// Every test source really runs: each <c>.cs</c> under a test folder (the package's Tests/ and
    /// dotnet/*Tests*/) is compiled by a test project that `dotnet test` runs, the package's test
    /// sources are also in the netstandard2.1 build (ExpressionBasis.Tests.Compat), and every
    /// project of the solution is built by `dotnet test`. A file no project compiles would be
    /// dead weight that looks like coverage (as dotnet/ExpressionBasis.Tests/Cli/ProgramTests.cs
    /// once was).
    /// </summary>
    public class TestSourcesTests
    {
        static string Root => RepositoryPaths.Root;

        static List<MsBuildProject> Solution() => MsBuildProject.FromSolution(Path.Combine(Root, "ExpressionBasis.sln"));

        static string Relative(string path) => Path.GetRelativePath(Root, path).Replace('\\', '/');

        /// <summary>The .cs files of a folder tree, leaving out build output and hidden folders.</summary>
        static IEnumerable<string> Sources(string folder)
        {
            foreach (var d in Directory.GetDirectories(folder))
            {
                var name = Path.GetFileName(d);
                if (name == "bin" || name == "obj" || name.StartsWith(".", StringComparison.Ordinal)) continue;
                foreach (var f in Sources(d)) yield return f;
            }
            foreach (var f in Directory.GetFiles(folder, "*.cs")) yield return f;
        }

        static IEnumerable<string> PackageTestSources() => Sources(Path.Combine(RepositoryPaths.Package, "Tests"));

        static IEnumerable<string> TestSources() =>
            PackageTestSources().Concat(Directory.GetDirectories(Path.Combine(Root, "dotnet"), "*Tests*").SelectMany(Sources));

        [Test]
        public void EveryTestSourceIsCompiledByATestProject()
        {
            var runners = Solution().Where(p => p.IsTestProject).ToList();
            Assert.That(runners.Select(p => p.Name), Is.SupersetOf(new[] { "ExpressionBasis.Tests", "ExpressionBasis.Unity.Tests" }));
            var sources = TestSources().ToList();
            Assert.That(sources, Has.Count.GreaterThan(30), "the test folders were not found");
            var orphans = sources.Where(f => !runners.Any(p => p.Compiles(f))).Select(Relative).ToList();
            Assert.That(orphans, Is.Empty, "test sources that no test project compiles, so `dotnet test` never runs them");
        }

        [Test]
        public void EveryPackageTestSourceIsInTheNetStandardBuild()
        {
            var compat = Solution().Single(p => p.Name == "ExpressionBasis.Tests.Compat");
            var missing = PackageTestSources().Where(f => !compat.Compiles(f)).Select(Relative).ToList();
            Assert.That(missing, Is.Empty, "package test sources that ExpressionBasis.Tests.Compat does not compile against netstandard2.1");
        }

        [Test]
        public void EverySolutionProjectIsBuiltByDotnetTest()
        {
            var projects = Solution();
            var onDisk = Directory.GetFiles(Path.Combine(Root, "dotnet"), "*.csproj", SearchOption.AllDirectories)
                .Where(p => !p.Split(Path.DirectorySeparatorChar).Any(s => s == "bin" || s == "obj"))
                .Select(Path.GetFullPath);
            Assert.That(projects.Select(p => p.FullPath), Is.SupersetOf(onDisk), "projects under dotnet/ missing from ExpressionBasis.sln");

            // `dotnet test` builds the test projects and what they reference (a non-test project on
            // its own is skipped by the VSTest target).
            var byPath = projects.ToDictionary(p => p.FullPath);
            var built = new HashSet<string>();
            var pending = new Stack<string>(projects.Where(p => p.IsTestProject).Select(p => p.FullPath));
            while (pending.Count > 0)
            {
                var path = pending.Pop();
                if (!built.Add(path)) continue;
                Assert.That(byPath.ContainsKey(path), Is.True, $"{Relative(path)} is referenced but not in the solution");
                foreach (var r in byPath[path].ProjectReferences) pending.Push(r);
            }
            var unbuilt = projects.Where(p => !built.Contains(p.FullPath)).Select(p => p.Name).ToList();
            Assert.That(unbuilt, Is.Empty, "projects that neither are test projects nor are referenced by one");
        }

        [Test]
        public void EveryCompileIncludeMatchesSomething()
        {
            // Guards the evaluation above: a pattern it misread would match nothing.
            var all = Directory.GetFiles(Path.Combine(Root, "Packages"), "*.cs", SearchOption.AllDirectories)
                .Concat(Sources(Path.Combine(Root, "dotnet"))).ToList();
            foreach (var project in Solution())
                foreach (var pattern in project.CompileIncludePatterns)
                    Assert.That(all.Any(f => Glob.Matches(pattern, f)), Is.True, $"{project.Name}: '{pattern}' matches no file");
        }

        [Test]
        public void GlobsFollowMsBuild()
        {
            Assert.That(Glob.Matches("/r/Tests/Editor/Core/**/*.cs", "/r/Tests/Editor/Core/A.cs"), Is.True);
            Assert.That(Glob.Matches("/r/Tests/Editor/Core/**/*.cs", "/r/Tests/Editor/Core/x/y/A.cs"), Is.True);
            Assert.That(Glob.Matches("/r/Tests/Editor/Core/**/*.cs", "/r/Tests/Editor/Unity/A.cs"), Is.False);
            Assert.That(Glob.Matches("/r/Tests/Editor/Core/**/*.cs", "/r/Tests/Editor/Core/A.cs.meta"), Is.False);
            Assert.That(Glob.Matches("/r/Runtime/Core/**", "/r/Runtime/Core/Meshes/Obj.cs"), Is.True);
            Assert.That(Glob.Matches("/r/Runtime/Core/**", "/r/Runtime/CoreX/Obj.cs"), Is.False);
            Assert.That(Glob.Matches("/r/a/../b/*.cs", "/r/b/B.cs"), Is.True);
            Assert.That(Glob.Matches("/r/b/B.cs", "/r/b/B.cs"), Is.True);
        }
    }
}
