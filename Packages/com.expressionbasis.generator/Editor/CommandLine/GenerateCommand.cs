using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.IO;
using ExpressionBasis.Output;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>`generate`'s options turned into the job's request: the shape paths expanded,
    /// the neutral meshes left out, one sink per output option. The command line and Unity's
    /// batch mode both build their request here.</summary>
    public static class GenerateCommand
    {
        public static GenerateRequest Request(GenerateOptions o)
        {
            if (o.SourceNeutral == null) throw new UsageException("--source-neutral is required");
            if (o.SourceShapes.Count == 0) throw new UsageException("--source-shapes is required");
            if (o.TargetNeutral == null) throw new UsageException("--target-neutral is required");
            if (o.PreviewViews.Count > 0 && o.PreviewPath == null) throw new UsageException("--preview-views needs --preview P.png");
            if (o.OutputFolder != null && File.Exists(o.OutputFolder))
                throw new UsageException($"--out {o.OutputFolder} is a file; it must be a folder (created if missing)");
            var shapes = ShapePaths.Expand(o.SourceShapes)
                .Where(p => !AtomicFile.SamePath(p, o.SourceNeutral) && !AtomicFile.SamePath(p, o.TargetNeutral))
                .ToList();
            var q = new GenerateRequest
            {
                SourceNeutralFile = o.SourceNeutral,
                TargetObjFile = o.TargetNeutral,
                MarkersFile = o.MarkersPath,
                AcceptMarkers = o.AcceptMarkers,
                MapFile = o.MapPath,
                Correspondence = new Correspondence.CorrespondenceOptions { RequireAllPieces = o.RequireAllPieces },
                Transfer = new TransferOptions { Pin = o.Pin, PinTolerance = o.PinTolerance, Align = o.Align, Threads = o.Threads, UnmatchedPieces = o.UnmatchedPieces, Locality = o.Locality,
                                             Closure = o.Closure ? new ClosureOptions() : null },
            };
            q.ShapeFiles.AddRange(shapes);
            q.ShapeNames.AddRange(shapes.Select(ShapePaths.ShapeName));
            if (o.OutputFolder != null) q.Sinks.Add(ObjFilesSink.InFolder(o.OutputFolder, q.ShapeNames));
            if (o.PreviewPath != null) q.Sinks.Add(new ContactSheetSink(o.PreviewPath, o.PreviewViews));
            if (o.GltfPath != null) q.Sinks.Add(new GltfSink(o.GltfPath));
            if (o.ReportPath != null) q.Sinks.Add(new ReportSink(o.ReportPath));
            return q;
        }

        /// <summary>The last line of a run: what was written and how the solve was held.</summary>
        public static string Summary(GenerateResult r, string outputFolder)
        {
            var t = r.Transfer;
            string held = $"{t.PinnedCount} of {r.TargetPositions.Length} vertices pinned, {t.AnchorCount} anchors";
            string warnings = r.Warnings.Count == 0 ? "" : $"; {r.Warnings.Count} warning{(r.Warnings.Count == 1 ? "" : "s")} above";
            return outputFolder != null
                ? $"wrote {r.ShapeNames.Count} expressions to {Path.GetFullPath(outputFolder)} ({held}{warnings})"
                : $"transferred {r.ShapeNames.Count} expressions ({held}{warnings})";
        }
    }
}
