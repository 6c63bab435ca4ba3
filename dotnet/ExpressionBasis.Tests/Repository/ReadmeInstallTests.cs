using System.IO;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>The README's install instructions work as written: the manifest lines name the
    /// package as package.json does and point at the folder that holds it, in the two forms the
    /// Unity manual gives ("Local folder or tarball paths": <c>file:</c> + path; "Git dependencies":
    /// the clone URL + <c>?path=/sub/folder</c>), and the command line's globs are shown quoted.</summary>
    public class ReadmeInstallTests
    {
        static string Root()
        {
            for (var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); dir != null; dir = dir.Parent)
                if (File.Exists(Path.Combine(dir.FullName, "ExpressionBasis.sln"))) return dir.FullName;
            Assert.Ignore("repository root not found above the test folder");
            return null;
        }

        static string Readme() => File.ReadAllText(Path.Combine(Root(), "README.md"));

        [Test]
        public void InstallLinesNameThePackageAndItsFolder()
        {
            var readme = Readme();
            Assert.That(readme, Does.Not.Contain("<owner>/<repo>"), "no bare placeholder for a URL");
            var file = Regex.Match(readme, "\"([a-z.]+)\": \"file:/[^\"]*?/(Packages/[^\"]+)\"");
            Assert.That(file.Success, Is.True, "a file: line with an absolute path");
            var git = Regex.Match(readme, "\"([a-z.]+)\": \"https://[^\"]+\\.git\\?path=/(Packages/[^\"#]+)\"");
            Assert.That(git.Success, Is.True, "a git URL line with ?path=");
            foreach (var m in new[] { file, git })
            {
                string folder = Path.Combine(Root(), m.Groups[2].Value);
                Assert.That(File.Exists(Path.Combine(folder, "package.json")), Is.True, m.Value + ": the folder holds the package");
                Assert.That(File.ReadAllText(Path.Combine(folder, "package.json")), Does.Contain($"\"name\": \"{m.Groups[1].Value}\""),
                    m.Value + ": the dependency's name is the package's");
            }
        }

        [Test]
        public void GlobsAreShownQuoted()
        {
            var readme = Readme();
            Assert.That(readme, Does.Contain("--source-shapes 'shapes/**/*.obj'"));
            Assert.That(Regex.IsMatch(readme, @"--source-shapes [^'\s`]*\*"), Is.False, "no unquoted glob example");
        }
    }
}
