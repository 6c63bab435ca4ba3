using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Runs a transfer on a worker thread so the editor stays responsive; the window polls
    /// <see cref="Phase"/>, <see cref="Fraction"/> and <see cref="Task"/> from EditorApplication.update.
    /// Files are written only after the solve has finished (each whole, via AtomicFile), and a
    /// cancel is honoured only before then, so a cancelled run leaves nothing behind.
    /// Meshes of different topology (other vertex counts or triangles, such as a Unity mesh
    /// whose vertices are not in the file's order) go through the core's marker-based
    /// correspondence first, then the transfer through its triangle map M.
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
            Report("reading", 0);
            var source = ObjMesh.Read(q.SourceNeutralFile, keepLayout: false);
            var shapes = new ObjMesh[q.ShapeFiles.Count];
            for (int i = 0; i < shapes.Length; i++)
            {
                cancel.ThrowIfCancellationRequested();
                shapes[i] = ObjMesh.Read(q.ShapeFiles[i], keepLayout: false);
                SourceShapeCheck.VertexCount(q.ShapeFiles[i], shapes[i].VertexCount, q.SourceNeutralFile, source.VertexCount);
                Report("reading", (i + 1.0) / shapes.Length);
            }

            var outcome = new TransferOutcome
            {
                SourceLayout = ObjToUnityLayout.Build(source),
                SourcePositions = source.Positions,
                SourceTriangles = source.Triangles,
                SourceShapes = shapes.Select(s => s.Positions).ToArray(),
            };
            var targetObj = ReadTarget(q, outcome);
            bool sameTopology = SameTopology(q, source, outcome);
            cancel.ThrowIfCancellationRequested();

            var input = new TransferInput
            {
                SourceNeutral = source.Positions,
                SourceTriangles = source.Triangles,
                SourceShapes = outcome.SourceShapes,
                TargetNeutral = outcome.TargetPositions,
                TargetTriangles = outcome.TargetTriangles,
            };
            if (!sameTopology)
            {
                var c = CorrespondOrReuse(q, source, outcome, cancel);
                outcome.Correspondence = c;
                input.Through(c);
                cancel.ThrowIfCancellationRequested();
            }
            var options = new TransferOptions { Pin = q.Pin };
            outcome.Result = DeformationTransfer.Run(input, options, (phase, f) => Report(phase, f), cancel);
            foreach (var shape in outcome.Result.Shapes)
                foreach (var p in shape)
                    if (!p.IsFinite) throw new InvalidOperationException("the solve produced a non-finite position; nothing was written");
            cancel.ThrowIfCancellationRequested();

            // Past this point the run is not cancelled: outputs are written whole.
            Report("writing", 0);
            if (q.ObjOutputFiles.Count > 0)
            {
                var template = targetObj ?? ObjMesh.FromFaces(q.TargetName, outcome.TargetPositions, Faces(outcome.TargetTriangles));
                for (int i = 0; i < q.ObjOutputFiles.Count; i++)
                    AtomicFile.WriteAllText(q.ObjOutputFiles[i], MeshToString.Write(template, outcome.Result.Shapes[i]));
            }
            Report("done", 1);
            return outcome;
        }

        /// <summary>True when vertex i of the source is vertex i of the target (same counts and
        /// triangles); otherwise markers are required, and their absence is an error.</summary>
        static bool SameTopology(TransferRequest q, ObjMesh source, TransferOutcome o)
        {
            int targetCount = o.TargetPositions.Length;
            string target = q.TargetObjFile ?? q.TargetName;
            if (targetCount == source.VertexCount && o.TargetTriangles.AsSpan().SequenceEqual(source.Triangles)) return true;
            if (q.Markers == null)
                throw new InputException(targetCount != source.VertexCount
                    ? $"{target}: {GenerateSettingsValidation.MarkersRequiredReason(source.VertexCount, targetCount)}"
                    : $"{target}: has the source's {targetCount} vertices but other triangles (a Unity mesh's vertices are not in the OBJ file's order); meshes of different topology need correspondence markers");
            return false;
        }

        /// <summary>The target's Unity layout, positions and triangles (the OBJ, read with its
        /// layout, or the welded Unity mesh); returns the OBJ, or null for a Unity mesh.</summary>
        static ObjMesh ReadTarget(TransferRequest q, TransferOutcome o)
        {
            if (q.TargetObjFile != null)
            {
                var targetObj = ObjMesh.Read(q.TargetObjFile, keepLayout: true);
                o.TargetLayout = ObjToUnityLayout.Build(targetObj);
                o.TargetPositions = targetObj.Positions;
                o.TargetTriangles = targetObj.Triangles;
                return targetObj;
            }
            o.TargetLayout = q.TargetMesh.Layout;
            o.TargetPositions = q.TargetMesh.Positions;
            o.TargetTriangles = q.TargetMesh.Triangles;
            return null;
        }

        /// <summary>The options of every correspondence the window computes (the command line's
        /// defaults); part of the cache key.</summary>
        static CorrespondenceOptions Options() => new CorrespondenceOptions();

        /// <summary>The correspondence from <see cref="TransferRequest.CorrespondenceCache"/> when it
        /// holds one for these meshes, markers and options, else computed (and stored there).
        /// Says which in the progress and in <see cref="TransferOutcome.CorrespondenceNote"/>.</summary>
        MeshCorrespondence CorrespondOrReuse(TransferRequest q, ObjMesh source, TransferOutcome o, CancellationToken cancel)
        {
            var cache = q.CorrespondenceCache;
            if (cache == null)
            {
                var computed = Correspond(q, source, o, cancel);
                o.CorrespondenceNote = $"Correspondence computed from {q.Markers.Pairs.Count} markers (not cached).";
                return computed;
            }
            Report("correspondence: looking in the cache", 0);
            var c = cache.GetOrCompute(source.Positions, source.Triangles, o.TargetPositions, o.TargetTriangles, q.Markers, Options(),
                                       () => Correspond(q, source, o, cancel), out var use);
            o.CorrespondenceReused = use.Reused;
            o.CorrespondenceCacheFile = use.File;
            int n = q.Markers.Pairs.Count;
            if (use.Reused)
            {
                o.CorrespondenceNote = $"Correspondence reused from the cache ({use.File}): it was computed before for these meshes and {n} markers.";
                Report("correspondence reused from the cache (same meshes and markers as before)", 1);
            }
            else if (use.StoreFailure == null)
            {
                o.CorrespondenceNote = $"Correspondence computed from {n} markers and cached ({use.File}): the next Generate with these meshes and markers reuses it.";
                Report("correspondence computed and cached", 1);
            }
            else
            {
                o.CorrespondenceNote = $"Correspondence computed from {n} markers; it could not be cached ({use.StoreFailure}).";
                Report("correspondence computed (not cached)", 1);
            }
            return c;
        }

        /// <summary>Writes the cached correspondence of this request's meshes and markers to
        /// <paramref name="destination"/> (a map file for <c>expression-basis generate --map</c>).
        /// Throws <see cref="InputException"/> when there is nothing to export: same topology (no
        /// map is needed), no markers, or no map cached yet (Generate computes and caches it).</summary>
        public static void ExportMap(TransferRequest q, string destination)
        {
            if (q.CorrespondenceCache == null) throw new ArgumentException("the request has no correspondence cache", nameof(q));
            var source = ObjMesh.Read(q.SourceNeutralFile, keepLayout: false);
            var o = new TransferOutcome();
            ReadTarget(q, o);
            string target = q.TargetObjFile ?? q.TargetName;
            if (o.TargetPositions.Length == source.VertexCount && o.TargetTriangles.AsSpan().SequenceEqual(source.Triangles))
                throw new InputException($"{target}: has the source's vertices and triangles: no correspondence map is needed (vertex i is vertex i)");
            if (q.Markers == null)
                throw new InputException($"{target}: a correspondence map needs correspondence markers");
            string key = CorrespondenceCache.Key(source.Positions, source.Triangles, o.TargetPositions, o.TargetTriangles, q.Markers, Options());
            if (!q.CorrespondenceCache.Export(key, MeshFingerprint.Of(source.VertexCount, source.Triangles),
                                              MeshFingerprint.Of(o.TargetPositions.Length, o.TargetTriangles), destination))
                throw new InputException("no correspondence has been computed yet for these meshes and markers: press Generate (it computes the correspondence and caches it), then export");
        }

        /// <summary>The core's correspondence from the markers: bad markers throw
        /// <see cref="MarkerException"/> naming the markers and the pair; each round reports its
        /// progress; the token is honoured between and within rounds.</summary>
        MeshCorrespondence Correspond(TransferRequest q, ObjMesh source, TransferOutcome o, CancellationToken cancel)
        {
            var options = Options();
            int rounds = 1 + options.ClosestPointWeights.Length, done = 0;
            Report($"correspondence from {q.Markers.Pairs.Count} markers: deforming the source onto the target", 0);
            return MeshCorrespondence.Compute(source.Positions, source.Triangles, o.TargetPositions, o.TargetTriangles,
                q.Markers, q.MarkersName, options, round =>
                {
                    done++;
                    Report(FormattableString.Invariant(
                        $"correspondence: round {done}/{rounds} done (distance to target: mean {round.MeanDistance:P2}, max {round.MaxDistance:P2} of the diagonal)"),
                        (double)done / rounds);
                }, cancel);
        }

        static List<int[]> Faces(int[] triangles)
        {
            var faces = new List<int[]>(triangles.Length / 3);
            for (int t = 0; t + 2 < triangles.Length; t += 3) faces.Add(new[] { triangles[t], triangles[t + 1], triangles[t + 2] });
            return faces;
        }

        void Report(string phase, double fraction)
        {
            _phase = phase;
            Volatile.Write(ref _fraction, Math.Max(0, Math.Min(1, fraction)));
            Progress?.Invoke(phase, fraction);
        }
    }
}
