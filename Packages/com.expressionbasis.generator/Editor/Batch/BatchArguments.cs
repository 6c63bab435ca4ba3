using System;
using System.Collections.Generic;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Picks the `generate` options out of Unity's own command line. Unity's flags take one dash
    /// (-batchmode, -projectPath P, -executeMethod M); the tool's take two, so everything from the
    /// first double-dash argument on is the tool's, exactly as the command line would get it.
    /// </summary>
    public static class BatchArguments
    {
        /// <summary>["generate", options...], or null when the command line has no tool options.</summary>
        public static string[] Extract(IReadOnlyList<string> unityArgs)
        {
            for (int i = 1; i < unityArgs.Count; i++)
            {
                if (!unityArgs[i].StartsWith("--", StringComparison.Ordinal)) continue;
                int start = unityArgs[i] == "--" ? i + 1 : i;
                var result = new List<string> { "generate" };
                for (int k = start; k < unityArgs.Count; k++) result.Add(unityArgs[k]);
                return result.Count > 1 ? result.ToArray() : null;
            }
            return null;
        }
    }
}
