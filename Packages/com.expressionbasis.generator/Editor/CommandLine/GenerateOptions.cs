using System.Collections.Generic;

namespace ExpressionBasis.Pipeline
{
    /// <summary>The options of `expression-basis generate`, shared by the command line and the
    /// Unity batch-mode entry point.</summary>
    public sealed class GenerateOptions
    {
        public string SourceNeutral { get; set; }
        public List<string> SourceShapes { get; } = new List<string>();
        public string TargetNeutral { get; set; }
        public string OutputFolder { get; set; }
        public bool Pin { get; set; } = true;
        public double PinTolerance { get; set; } = 1e-6;
        public bool Align { get; set; } = true;
        /// <summary>Locality: each shape moves only where the template's moves (off: --no-locality).</summary>
        public bool Locality { get; set; } = true;
        /// <summary>Closure (issue 8): target points meet where the source's surfaces do; --no-closure turns it off.</summary>
        public bool Closure { get; set; } = true;
        public string ReportPath { get; set; }
        /// <summary>A glTF 2.0 file with the target and one morph target per expression.</summary>
        public string GltfPath { get; set; }
        /// <summary>A PNG contact sheet: a grid of expressions, neutral first, the source's above the target's.</summary>
        public string PreviewPath { get; set; }
        /// <summary>The contact sheet's views, side by side in each cell (none given: the front view).</summary>
        public List<Output.ContactSheetView> PreviewViews { get; } = new List<Output.ContactSheetView>();
        /// <summary>Correspondence markers (different topologies).</summary>
        public string MarkersPath { get; set; }
        /// <summary>Use markers whose residual after their similarity alignment is above 10% of the
        /// target's diagonal (refused otherwise).</summary>
        public bool AcceptMarkers { get; set; }
        /// <summary>A saved triangle map (different topologies).</summary>
        public string MapPath { get; set; }
        /// <summary>Refuse a source piece without a marker (off: it is left out of the transfer).</summary>
        public bool RequireAllPieces { get; set; }
        /// <summary>What the target's pieces without a counterpart do: stay at the neutral or follow.</summary>
        public Solve.UnmatchedPieceMotion UnmatchedPieces { get; set; } = Solve.UnmatchedPieceMotion.Stay;
        /// <summary>Print progress on stderr.</summary>
        public bool Quiet { get; set; }
        /// <summary>Cores to use (0: all).</summary>
        public int Threads { get; set; }
    }
}
