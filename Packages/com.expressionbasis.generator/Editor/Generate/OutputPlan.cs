using System;
using System.Collections.Generic;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Where Generate will write, worked out before anything runs so that the user can be asked
    /// once about every existing asset it would replace (and so a cancel or a "no" leaves the
    /// project as it was).
    /// </summary>
    public sealed class OutputPlan
    {
        public string MeshAssetPath;
        public string PrefabPath;
        /// <summary>One per expression when OBJs are written, else empty.</summary>
        public List<string> ObjPaths = new List<string>();
        /// <summary>Blendshapes of a Unity mesh target that the expressions would replace in its
        /// copy (same names); the target mesh itself is never changed.</summary>
        public List<string> ReplacedShapes = new List<string>();

        public static OutputPlan For(GenerateSettings s, IReadOnlyList<string> shapeNames)
        {
            string folder = s.OutputFolder.Replace('\\', '/').TrimEnd('/');
            string stem = SafeName(string.IsNullOrEmpty(s.TargetName) ? "Target" : s.TargetName);
            var plan = new OutputPlan
            {
                MeshAssetPath = $"{folder}/{stem}_ExpressionBasis.asset",
                PrefabPath = s.CreatePrefab && !s.AssignToTarget ? $"{folder}/{stem}_ExpressionBasis.prefab" : null,
            };
            var wanted = new HashSet<string>(shapeNames);
            foreach (var n in s.TargetShapeNames) if (wanted.Contains(n)) plan.ReplacedShapes.Add(n);
            if (s.WriteObjs)
                foreach (var n in shapeNames) plan.ObjPaths.Add($"{folder}/{stem}_{SafeName(n)}.obj");
            return plan;
        }

        public IEnumerable<string> AllPaths()
        {
            yield return MeshAssetPath;
            if (PrefabPath != null) yield return PrefabPath;
            foreach (var p in ObjPaths) yield return p;
        }

        /// <summary>The planned paths that already exist (per <paramref name="exists"/>).</summary>
        public List<string> Conflicts(Func<string, bool> exists)
        {
            var c = new List<string>();
            foreach (var p in AllPaths()) if (exists(p)) c.Add(p);
            return c;
        }

        /// <summary>What a confirmation must list before Generate replaces anything: existing
        /// paths (per <paramref name="exists"/>) and the target's blendshapes of the same names.
        /// Null when nothing would be replaced.</summary>
        public string ReplaceMessage(Func<string, bool> exists)
        {
            var lines = new List<string>();
            var c = Conflicts(exists);
            if (c.Count > 0) lines.Add("Generate would replace:\n" + string.Join("\n", c));
            if (ReplacedShapes.Count > 0)
                lines.Add("The target mesh already has blendshapes of these names; its copy gets the new ones instead (its other blendshapes are kept):\n" + string.Join("\n", ReplacedShapes));
            return lines.Count == 0 ? null : string.Join("\n\n", lines);
        }

        /// <summary>A file-name-safe form: path separators and reserved characters become '_'.</summary>
        public static string SafeName(string name)
        {
            var chars = name.ToCharArray();
            for (int i = 0; i < chars.Length; i++)
                if ("/\\:*?\"<>|".IndexOf(chars[i]) >= 0 || char.IsControl(chars[i])) chars[i] = '_';
            return new string(chars);
        }
    }
}
