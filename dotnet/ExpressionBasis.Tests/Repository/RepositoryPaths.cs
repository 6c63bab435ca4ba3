using System.IO;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>Where the repository and the package are, found from the test's own folder.</summary>
    static class RepositoryPaths
    {
        public static string Root
        {
            get
            {
                for (var dir = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); dir != null; dir = dir.Parent)
                    if (File.Exists(Path.Combine(dir.FullName, "ExpressionBasis.sln"))) return dir.FullName;
                Assert.Ignore("repository root not found above the test folder");
                return null;
            }
        }

        public static string Package => Path.Combine(Root, "Packages", "com.expressionbasis.generator");
    }
}
