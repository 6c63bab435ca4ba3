using System.Collections.Generic;

namespace ExpressionBasis.Unity
{
    /// <summary>What is wrong with a marker set for meshes of the given sizes, one sentence per
    /// problem, so the window can list them all rather than stop at the first.</summary>
    public static class MarkerValidation
    {
        public static List<string> Problems(IReadOnlyList<MarkerPair> pairs, int sourceVertexCount, int targetVertexCount)
        {
            var problems = new List<string>();
            var sources = new Dictionary<int, int>();
            var targets = new Dictionary<int, int>();
            for (int i = 0; i < pairs.Count; i++)
            {
                var p = pairs[i];
                string label = $"marker {i + 1}" + (p.Name != null ? $" ({p.Name})" : "");
                if (p.Source < 0 || p.Source >= sourceVertexCount)
                    problems.Add($"{label}: source vertex {p.Source} is out of range (the source has {sourceVertexCount} vertices)");
                if (p.Target < 0 || p.Target >= targetVertexCount)
                    problems.Add($"{label}: target vertex {p.Target} is out of range (the target has {targetVertexCount} vertices)");
                // A vertex in two pairs would pull one point towards two places.
                if (sources.TryGetValue(p.Source, out int s))
                    problems.Add($"{label}: source vertex {p.Source} is already used by marker {s + 1}");
                else sources.Add(p.Source, i);
                if (targets.TryGetValue(p.Target, out int t))
                    problems.Add($"{label}: target vertex {p.Target} is already used by marker {t + 1}");
                else targets.Add(p.Target, i);
            }
            return problems;
        }
    }
}
