using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>
    /// Everything one run of <see cref="GenerateJob"/> needs, as plain data: which meshes to read,
    /// how to relate them, how to transfer, and where the result goes (<see cref="Sinks"/>).
    /// The command line, the Unity window and Unity's batch mode each fill one of these; they
    /// differ only in where the values come from.
    /// </summary>
    public sealed class GenerateRequest
    {
        public string SourceNeutralFile;
        /// <summary>One OBJ per expression, already expanded (no folders or globs here).</summary>
        public List<string> ShapeFiles = new List<string>();
        /// <summary>The expressions' names, one per <see cref="ShapeFiles"/> entry, unique
        /// (ignoring case: they become file and blendshape names).</summary>
        public List<string> ShapeNames = new List<string>();

        /// <summary>The target as an OBJ file (its layout is kept in the outputs) …</summary>
        public string TargetObjFile;
        /// <summary>… or as positions and triangles already in memory (a welded Unity mesh).</summary>
        public InMemoryTarget TargetMesh;

        /// <summary>Correspondence markers, when the meshes differ in topology: a file …</summary>
        public string MarkersFile;
        /// <summary>… or a set already read (the Unity marker asset's pairs).</summary>
        public MarkerSet Markers;
        /// <summary>Names the markers in messages when they did not come from a file.</summary>
        public string MarkersName;
        /// <summary>Use markers whose residual after the similarity alignment is above
        /// <see cref="MarkerCheck.RefuseRms"/> of the target's diagonal (--accept-markers); they are
        /// refused otherwise. Either way such markers are warned about.</summary>
        public bool AcceptMarkers;
        /// <summary>A saved triangle map instead of markers.</summary>
        public string MapFile;
        /// <summary>Where computed correspondences are kept between runs; null computes every time.</summary>
        public ICorrespondenceCache CorrespondenceCache;
        /// <summary>The correspondence solve's settings (its <see cref="CorrespondenceOptions.Align"/>
        /// follows <see cref="Transfer"/>'s).</summary>
        public CorrespondenceOptions Correspondence = new CorrespondenceOptions();

        public TransferOptions Transfer = new TransferOptions();

        /// <summary>Where the result is written, in this order, once the solve has succeeded.</summary>
        public List<IResultSink> Sinks = new List<IResultSink>();

        /// <summary>What names the target in messages.</summary>
        public string TargetName => TargetObjFile ?? TargetMesh?.Name ?? "target";

        /// <summary>The marker source named in messages.</summary>
        public string MarkersLabel => MarkersFile ?? MarkersName ?? "correspondence markers";
    }

    /// <summary>A target given as data rather than a file (for example a Unity mesh, welded by position).</summary>
    public sealed class InMemoryTarget
    {
        public string Name;
        public Vec3[] Positions;
        public int[] Triangles;
        /// <summary>Added to the "different topology" message: why the vertex order may differ.</summary>
        public string TopologyHint;
    }
}
