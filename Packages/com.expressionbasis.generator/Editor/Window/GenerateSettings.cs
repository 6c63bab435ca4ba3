using System;
using System.Collections.Generic;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>What the window knows before Generate, reduced to values, so the checks that
    /// enable the button and explain why it is disabled can be tested.</summary>
    public sealed class GenerateSettings
    {
        public string SourceNeutralPath;
        public List<ShapeEntry> Shapes = new List<ShapeEntry>();
        /// <summary>Set when the target is an OBJ asset; otherwise <see cref="TargetIsMesh"/>.</summary>
        public string TargetObjPath;
        public bool TargetIsMesh;
        public string TargetName;
        public bool HasMarkers;
        /// <summary>The markers' problems against the two vertex counts (the core's
        /// MarkerSet.Validate: out of range, duplicates, by pair number); empty when none or unknown.</summary>
        public List<string> MarkerProblems = new List<string>();
        public string OutputFolder = "Assets/ExpressionBasis";
        public bool Pin = true;
        /// <summary>The command line's --pin-tolerance: a vertex is still when no expression moves it
        /// more than this fraction of the source's bounding-box diagonal.</summary>
        public double PinTolerance = 1e-6;
        /// <summary>The command line's alignment (off: --no-align).</summary>
        public bool Align = true;
        /// <summary>Locality: each shape moves only where the template's moves (off: --no-locality).</summary>
        public bool Locality = true;
        /// <summary>The command line's closure (off: --no-closure): where a source expression brings
        /// two surfaces into contact (lids, lips), the target's meet too.</summary>
        public bool Closure = true;
        /// <summary>The command line's --accept-markers: use markers whose residual after their
        /// similarity alignment is above 10% of the target's diagonal (refused otherwise).</summary>
        public bool AcceptMarkers;
        /// <summary>The command line's --require-all-pieces (off: source pieces without a marker are left out).</summary>
        public bool RequireAllPieces;
        /// <summary>The command line's --unmatched-pieces: the target's pieces without a counterpart stay or follow.</summary>
        public ExpressionBasis.Solve.UnmatchedPieceMotion UnmatchedPieces = ExpressionBasis.Solve.UnmatchedPieceMotion.Stay;
        public bool WriteObjs;
        public bool CreatePrefab = true;
        public bool AddToScene = true;
        /// <summary>The target is a SkinnedMeshRenderer (or an object with one): its mesh can be
        /// replaced by the result on the renderer itself, keeping its bones.</summary>
        public bool TargetIsSkinned;
        /// <summary>Give the result to the target's own SkinnedMeshRenderer (undoable) instead of
        /// creating a new, unrigged object; then no prefab or scene object is made.</summary>
        public bool AssignToTarget;
        /// <summary>Blendshape names the Unity mesh target already has (its copy keeps them;
        /// those named like an expression are replaced, after a confirmation).</summary>
        public List<string> TargetShapeNames = new List<string>();

        /// <summary>The editor is in (or entering) Play Mode (EditorApplication.isPlayingOrWillChangePlaymode).</summary>
        public bool InPlayMode;

        /// <summary>Vertex counts, when the meshes could be read (−1 unknown).</summary>
        public int SourceVertexCount = -1;
        public int TargetVertexCount = -1;
    }

    public static class GenerateSettingsValidation
    {
        /// <summary>Every reason Generate cannot run yet, in the order the fields appear.</summary>
        public static List<string> Problems(GenerateSettings s)
        {
            var p = new List<string>();
            if (s.InPlayMode)
                p.Add("Generate is not available in Play Mode: scene objects there are play-mode copies and their meshes may not be readable. Exit Play Mode first.");
            if (string.IsNullOrEmpty(s.SourceNeutralPath)) p.Add("Choose the source neutral (an OBJ asset).");
            else if (!ShapeList.IsObj(s.SourceNeutralPath)) p.Add($"The source neutral must be an OBJ asset: {s.SourceNeutralPath} is not.");
            if (s.Shapes.Count == 0) p.Add("Add at least one source expression (drag OBJ assets onto the list).");
            foreach (var d in new ShapeList(s.Shapes).DuplicateNames())
                p.Add($"Two source expressions are named '{d}': blendshape names must be unique; rename one file.");
            if (string.IsNullOrEmpty(s.TargetObjPath) && !s.TargetIsMesh)
                p.Add("Choose the target neutral (an OBJ asset, or a Mesh or SkinnedMeshRenderer from the scene).");
            if (s.SourceVertexCount >= 0 && s.TargetVertexCount >= 0 && s.SourceVertexCount != s.TargetVertexCount && !s.HasMarkers)
                p.Add(MarkersRequiredReason(s.SourceVertexCount, s.TargetVertexCount));
            // Markers are used when the topologies differ; then their problems stop Generate here,
            // before the solve (the correspondence checks the rest: degenerate, too few, unmarked pieces).
            if (s.SourceVertexCount >= 0 && s.TargetVertexCount >= 0 && s.SourceVertexCount != s.TargetVertexCount && s.HasMarkers)
                foreach (var m in s.MarkerProblems) p.Add("Correspondence markers: " + m);
            if (s.AssignToTarget && !s.TargetIsSkinned)
                p.Add("Assign to the target's renderer needs a SkinnedMeshRenderer (or an object with one) as the target neutral.");
            if (!(s.PinTolerance >= 0 && s.PinTolerance < 1))
                p.Add("The pin tolerance must be at least 0 and below 1 (a fraction of the source's size; 1e-6 is the default).");
            if (!IsUnderAssets(s.OutputFolder))
                p.Add("The output folder must be inside the project's Assets folder (for example Assets/ExpressionBasis).");
            return p;
        }

        public static string MarkersRequiredReason(int sourceCount, int targetCount) =>
            $"Correspondence markers are required: the source has {sourceCount} vertices and the target {targetCount}, " +
            "so the meshes differ in topology and vertex i of one is not vertex i of the other.";

        public static bool IsUnderAssets(string folder)
        {
            if (string.IsNullOrEmpty(folder)) return false;
            var f = folder.Replace('\\', '/').TrimEnd('/');
            if (f.Contains("/../") || f.EndsWith("/..", StringComparison.Ordinal)) return false;
            return f == "Assets" || f.StartsWith("Assets/", StringComparison.Ordinal);
        }
    }
}
