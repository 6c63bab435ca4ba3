using System;
using System.IO;
using NUnit.Framework;

namespace ExpressionBasis.Tests
{
    /// <summary>Finds ../shared/data beside the repository (or $EXPRESSION_BASIS_DATA); tests that
    /// need it are ignored with a message where it is absent, as on a user's machine.</summary>
    public static class SharedData
    {
        public static string Folder(string name)
        {
            var env = Environment.GetEnvironmentVariable("EXPRESSION_BASIS_DATA");
            if (!string.IsNullOrEmpty(env) && Directory.Exists(Path.Combine(env, name))) return Path.Combine(env, name);
            foreach (var start in new[] { TestContext.CurrentContext.TestDirectory, Directory.GetCurrentDirectory() })
            {
                for (var dir = new DirectoryInfo(start); dir != null; dir = dir.Parent)
                {
                    var candidate = Path.Combine(dir.FullName, "shared", "data", name);
                    if (Directory.Exists(candidate)) return candidate;
                    candidate = Path.Combine(dir.FullName, "..", "shared", "data", name);
                    if (Directory.Exists(candidate)) return Path.GetFullPath(candidate);
                }
            }
            return null;
        }

        /// <summary>The ICT Face Model folder, or an ignored test saying why.</summary>
        public static string IctOrIgnore()
        {
            var folder = Folder("ict-facekit");
            if (folder == null || !File.Exists(Path.Combine(folder, "generic_neutral_mesh.obj")))
                Assert.Ignore("../shared/data/ict-facekit is absent (it is not shipped with the project): ICT tests skipped");
            return folder;
        }
    }
}
