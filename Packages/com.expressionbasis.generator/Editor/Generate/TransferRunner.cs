using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;
using ExpressionBasis.Output;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Runs the core's <see cref="GenerateJob"/> (the command line's job) on a worker thread so the
    /// editor stays responsive; the window polls <see cref="Phase"/>, <see cref="Fraction"/> and
    /// <see cref="Task"/> from EditorApplication.update. All checks (topology, vertex counts,
    /// markers, non-finite results, output collisions) are the job's. Files are written only after
    /// the solve has finished (each whole), so a cancelled run leaves nothing behind; the Unity
    /// assets are made afterwards on the main thread from the <see cref="TransferOutcome"/>.
    /// </summary>
    public sealed class TransferRunner
    {
        readonly CancellationTokenSource _cancel = new CancellationTokenSource();
        volatile string _phase = "starting";
        double _fraction;

        public Task<TransferOutcome> Task { get; private set; }
        public string Phase => _phase;
        public float Fraction => (float)Volatile.Read(ref _fraction);

        /// <summary>Also told every phase and fraction (on the worker thread), for logs and tests.</summary>
        public Action<string, double> Progress { get; set; }

        public void Cancel() => _cancel.Cancel();

        public static TransferRunner Start(TransferRequest request)
        {
            var r = new TransferRunner();
            r.Task = System.Threading.Tasks.Task.Run(() => r.Run(request, r._cancel.Token));
            return r;
        }

        /// <summary>The transfer itself, synchronous (also what the tests call).</summary>
        public TransferOutcome Run(TransferRequest q, CancellationToken cancel)
        {
            CheckMarkersAreForTheseMeshes(q);
            var job = new GenerateJob { Progress = Report, Cancel = cancel };
            var result = job.Run(JobRequest(q));
            return TransferOutcome.From(result, q.TargetMesh);
        }

        /// <summary>The core job's request for the window's: the same options as the command line,
        /// the OBJ per expression at the planned paths, and the Unity mesh target when there is one.</summary>
        public static GenerateRequest JobRequest(TransferRequest q)
        {
            var r = new GenerateRequest
            {
                SourceNeutralFile = q.SourceNeutralFile,
                TargetObjFile = q.TargetObjFile,
                TargetMesh = q.TargetMesh == null ? null : new InMemoryTarget
                {
                    Name = q.TargetName,
                    Positions = q.TargetMesh.Positions,
                    Triangles = q.TargetMesh.Triangles,
                    TopologyHint = "a Unity mesh's vertices are welded and ordered by Unity's importer, not as in the OBJ file",
                },
                Markers = q.Markers,
                MarkersName = q.MarkersName,
                AcceptMarkers = q.AcceptMarkers,
                CorrespondenceCache = q.CorrespondenceCache,
                Correspondence = new CorrespondenceOptions { RequireAllPieces = q.RequireAllPieces },
                Transfer = q.Transfer,
            };
            r.ShapeFiles.AddRange(q.ShapeFiles);
            r.ShapeNames.AddRange(q.ShapeNames);
            if (q.ObjOutputFiles.Count > 0) r.Sinks.Add(new ObjFilesSink(q.ObjOutputFiles, "OBJ output"));
            r.Sinks.AddRange(q.Sinks);
            return r;
        }

        /// <summary>Writes the cached correspondence of this request's meshes and markers to
        /// <paramref name="destination"/> (a map file for <c>expression-basis generate --map</c>).
        /// Throws <see cref="InputException"/> when there is nothing to export: same topology (no
        /// map is needed), no markers, or no map cached yet (Generate computes and caches it).</summary>
        public static void ExportMap(TransferRequest q, string destination)
        {
            if (q.CorrespondenceCache == null) throw new ArgumentException("the request has no correspondence cache", nameof(q));
            var source = ObjMesh.Read(q.SourceNeutralFile, keepLayout: false);
            var targetPositions = q.TargetObjFile != null ? null : q.TargetMesh.Positions;
            var targetTriangles = q.TargetObjFile != null ? null : q.TargetMesh.Triangles;
            if (q.TargetObjFile != null)
            {
                var t = ObjMesh.Read(q.TargetObjFile, keepLayout: false);
                targetPositions = t.Positions;
                targetTriangles = t.Triangles;
            }
            string target = q.TargetObjFile ?? q.TargetName;
            if (targetPositions.Length == source.VertexCount && targetTriangles.AsSpan().SequenceEqual(source.Triangles))
                throw new InputException($"{target}: has the source's vertices and triangles: no correspondence map is needed (vertex i is vertex i)");
            if (q.Markers == null)
                throw new InputException($"{target}: a correspondence map needs correspondence markers");
            var options = GenerateJob.CorrespondenceOptionsOf(JobRequest(q));
            string key = CorrespondenceCache.Key(source.Positions, source.Triangles, targetPositions, targetTriangles, q.Markers, options);
            if (!q.CorrespondenceCache.Export(key, MeshFingerprint.Of(source.VertexCount, source.Triangles),
                                              MeshFingerprint.Of(targetPositions.Length, targetTriangles), destination))
                throw new InputException("no correspondence has been computed yet for these meshes and markers: press Generate (it computes the correspondence and caches it), then export");
        }

        /// <summary>Refuses markers that were placed on other meshes than the request's (their
        /// fingerprints, <see cref="MarkerMeshes"/>), when the markers are used at all (the meshes
        /// differ in topology). Markers that do not record their meshes are not checked.</summary>
        public static void CheckMarkersAreForTheseMeshes(TransferRequest q)
        {
            if (q.Markers == null || q.MarkersMadeFor == null) return;
            var source = MarkerMeshes.OfObjFile(q.SourceNeutralFile);
            var target = q.TargetObjFile != null ? MarkerMeshes.OfObjFile(q.TargetObjFile) : MarkerMeshes.OfWelded(q.TargetMesh);
            if (source.Equals(target)) return; // same topology: vertex i is vertex i, the markers are not used
            string why = q.MarkersMadeFor.Mismatch(ProjectPath(q.SourceNeutralFile), source,
                q.TargetObjFile != null ? ProjectPath(q.TargetObjFile) : q.TargetName, target);
            if (why != null) throw new InputException($"Correspondence markers: {q.MarkersName}: {why}");
        }

        /// <summary>Assets/… for a file inside the project (the working directory), else the full path.</summary>
        static string ProjectPath(string file)
        {
            string root = System.IO.Directory.GetCurrentDirectory().Replace('\\', '/').TrimEnd('/') + "/";
            string f = file.Replace('\\', '/');
            return f.StartsWith(root, StringComparison.Ordinal) ? f.Substring(root.Length) : f;
        }

        void Report(string phase, double fraction)
        {
            _phase = phase;
            Volatile.Write(ref _fraction, Math.Max(0, Math.Min(1, fraction)));
            Progress?.Invoke(phase, fraction);
        }
    }
}
