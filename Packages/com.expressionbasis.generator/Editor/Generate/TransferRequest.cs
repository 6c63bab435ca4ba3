using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Everything the background transfer needs, as plain data gathered on the main
    /// thread (Unity objects may not be touched from another thread).</summary>
    public sealed class TransferRequest
    {
        public string SourceNeutralFile;
        public List<string> ShapeFiles = new List<string>();
        public List<string> ShapeNames = new List<string>();
        /// <summary>The target as an OBJ file, or null when <see cref="TargetMesh"/> is set.</summary>
        public string TargetObjFile;
        /// <summary>A Unity mesh target, already welded by position.</summary>
        public WeldedMesh TargetMesh;
        public string TargetName;
        /// <summary>The correspondence markers (a copy of the asset's pairs); null when none were
        /// given. Used only when the meshes differ in topology.</summary>
        public MarkerSet Markers;
        /// <summary>Names the markers in messages (the asset's path).</summary>
        public string MarkersName = "correspondence markers";
        /// <summary>Use markers with a residual above 10% of the target's diagonal (the command
        /// line's --accept-markers); they are refused otherwise.</summary>
        public bool AcceptMarkers;
                /// <summary>Pinning, its tolerance, alignment, cores and what the target's pieces without a
        /// counterpart do: the command line's options.</summary>
        public TransferOptions Transfer = new TransferOptions();
        /// <summary>The command line's --require-all-pieces: refuse a source piece that no marker
        /// touches instead of leaving it out.</summary>
        public bool RequireAllPieces;
        /// <summary>Where correspondences are kept between runs (the window's and batch mode's:
        /// the project's Library/ExpressionBasis/Maps); null computes every time.</summary>
        public CorrespondenceCache CorrespondenceCache;
        /// <summary>Other outputs of the same job (glTF, report, …), written on the worker thread after the OBJs.</summary>
        public List<ExpressionBasis.Pipeline.IResultSink> Sinks = new List<ExpressionBasis.Pipeline.IResultSink>();
        /// <summary>Full paths of the OBJ per expression to write, or empty.</summary>
        public List<string> ObjOutputFiles = new List<string>();
        /// <summary>The project folder (Assets/…) the results go to; made through the AssetDatabase
        /// on the main thread before the worker starts (<see cref="WindowRun.Start(TransferRequest)"/>),
        /// so that the worker's OBJ files land in a folder Unity knows. Null: none.</summary>
        public string OutputFolder;
        /// <summary>The meshes the markers were placed on (<see cref="CorrespondenceMarkers.MadeFor"/>);
        /// null when the asset does not say.</summary>
        public MarkerMeshes MarkersMadeFor;
    }
}
