using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Cli
{
    /// <summary>The ICT Face Model's folder as the benchmarks read it: its neutral, and its
    /// expressions (every OBJ but the neutral and the identity modes), in name order.</summary>
    static class IctFolder
    {
        /// <summary>The neutral's path; a usage error where <paramref name="ict"/> is not the ICT folder.</summary>
        public static string Neutral(string ict)
        {
            var path = Path.Combine(ict, "generic_neutral_mesh.obj");
            if (!File.Exists(path)) throw new UsageException($"{ict}: no generic_neutral_mesh.obj: not the ICT Face Model folder");
            return path;
        }

        public static List<string> ExpressionFiles(string ict) => Directory.GetFiles(ict, "*.obj").Where(f =>
        {
            var n = Path.GetFileNameWithoutExtension(f);
            return n != "generic_neutral_mesh" && !n.StartsWith("identity", StringComparison.Ordinal);
        }).OrderBy(f => f, StringComparer.Ordinal).ToList();
    }
}
