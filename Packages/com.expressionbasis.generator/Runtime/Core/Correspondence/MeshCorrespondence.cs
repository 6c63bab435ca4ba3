using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using ExpressionBasis.Geometry;
using ExpressionBasis.Gradients;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Everything the transfer needs to cross topologies, computed once per character pair:
    /// the similarity alignment, the triangle map M and where each target vertex sits on the source.
    /// </summary>
    public sealed class MeshCorrespondence
    {
        public SimilarityTransform Alignment { get; set; }
        public TriangleMap Map { get; set; }
        public VertexCorrespondence Vertices { get; set; }
        public List<CorrespondenceRound> Rounds { get; } = new List<CorrespondenceRound>();
        /// <summary>Seconds per phase of <see cref="Compute"/> (not kept in a saved map).</summary>
        public List<KeyValuePair<string, double>> Timings { get; } = new List<KeyValuePair<string, double>>();
        /// <summary>Target triangles that got their partners from neighbours.</summary>
        public int PropagatedTriangles { get; set; }
        public MeshFingerprint Source { get; set; }
        public MeshFingerprint Target { get; set; }
        public Vec3[] DeformedSource { get; set; }

        /// <summary>Validates the markers against both meshes, deforms the source onto the target,
        /// and builds M. <paramref name="markerFile"/> names the markers in messages. Source pieces
        /// that no marker touches are left out of the fit and of M (refused instead with
        /// <see cref="CorrespondenceOptions.RequireAllPieces"/>); target pieces that no marker
        /// touches get no partners (the transfer holds them or moves them rigidly).</summary>
        public static MeshCorrespondence Compute(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                                 MarkerSet markers, string markerFile, CorrespondenceOptions options = null,
                                                 Action<CorrespondenceRound> progress = null, CancellationToken cancel = default)
        {
            options ??= new CorrespondenceOptions();
            Validate(source, sourceTriangles, target, targetTriangles, markers, markerFile, options.RequireAllPieces);
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var marked = MarkedTriangles(source, sourceTriangles, markers);
            var deformation = CorrespondenceSolver.Deform(source, sourceTriangles, target, targetTriangles, markers, options, progress, cancel, marked);
            double fitSeconds = clock.Elapsed.TotalSeconds;
            double diagonal = Bounds.Diagonal(target);
            var sourceValid = ValidTriangles(deformation.Deformed, sourceTriangles);
            for (int t = 0; t < sourceValid.Length; t++) sourceValid[t] &= marked[t];
            var targetValid = ValidTriangles(target, targetTriangles);
            var pieces = new PieceMatching(source.Length, sourceTriangles, target.Length, targetTriangles, markers);
            // The deformed source's tree serves M and the vertices; both trees built side by side.
            // The fit's target tree is over every triangle: where all are usable it is the very
            // tree M needs (the same triangles, the same nodes), and is not built again.
            TriangleTree sourceTree = null, targetTree = Array.IndexOf(targetValid, false) < 0 ? deformation.TargetTree : null;
            if (targetTree != null) sourceTree = new TriangleTree(deformation.Deformed, sourceTriangles, sourceValid);
            else System.Threading.Tasks.Parallel.Invoke(new System.Threading.Tasks.ParallelOptions { MaxDegreeOfParallelism = Environment.ProcessorCount },
                () => sourceTree = new TriangleTree(deformation.Deformed, sourceTriangles, sourceValid),
                () => targetTree = new TriangleTree(target, targetTriangles, targetValid));
            var map = TriangleMapBuilder.Build(deformation.Deformed, sourceTriangles, sourceValid, target, targetTriangles, targetValid,
                                               options.MaxDistance * diagonal, pieces, Math.Max(0, options.CoverageRings), out int propagated,
                                               sourceTree, targetTree);
            double mapSeconds = clock.Elapsed.TotalSeconds;
            var vertices = TriangleMapBuilder.Vertices(deformation.Deformed, sourceTriangles, sourceValid, target, targetTriangles, pieces, sourceTree);
            var result = new MeshCorrespondence
            {
                Alignment = deformation.Alignment,
                Map = map,
                Vertices = vertices,
                PropagatedTriangles = propagated,
                Source = MeshFingerprint.Of(source.Length, sourceTriangles),
                Target = MeshFingerprint.Of(target.Length, targetTriangles),
                DeformedSource = deformation.Deformed,
            };
            result.Rounds.AddRange(deformation.Rounds);
            double rounds = deformation.Rounds.Sum(r => r.Seconds);
            result.Timings.Add(new KeyValuePair<string, double>("fit setup", deformation.SetupSeconds));
            result.Timings.Add(new KeyValuePair<string, double>("fit rounds", rounds));
            result.Timings.Add(new KeyValuePair<string, double>("map M", mapSeconds - fitSeconds));
            result.Timings.Add(new KeyValuePair<string, double>("target vertices", clock.Elapsed.TotalSeconds - mapSeconds));
            return result;
        }

        /// <summary>Source triangles in a piece that some marker touches: the pieces that are
        /// transferred. Pieces by usable triangles, as <see cref="Validate"/> counts them, so that
        /// every piece the fit solves for holds a marker.</summary>
        public static bool[] MarkedTriangles(Vec3[] source, int[] sourceTriangles, MarkerSet markers)
        {
            var valid = ValidTriangles(source, sourceTriangles);
            var piece = MeshAdjacency.Pieces(source.Length, sourceTriangles, valid, out int pieces);
            var marked = new bool[pieces];
            foreach (var p in markers.Pairs)
                if ((uint)p.Source < (uint)piece.Length && piece[p.Source] >= 0) marked[piece[p.Source]] = true;
            var result = new bool[valid.Length];
            for (int t = 0; t < valid.Length; t++) result[t] = valid[t] && marked[piece[sourceTriangles[3 * t]]];
            return result;
        }

        static bool[] ValidTriangles(Vec3[] p, int[] tri)
        {
            double d = Bounds.Diagonal(p);
            var valid = new bool[tri.Length / 3];
            for (int t = 0; t < valid.Length; t++)
                valid[t] = !Degeneracy.IsDegenerate(p[tri[3 * t]], p[tri[3 * t + 1]], p[tri[3 * t + 2]], d);
            return valid;
        }

        /// <summary>
        /// Bad markers stop with a message naming the marker file and the pair: indices out of
        /// range, duplicates, a marker on a vertex that only degenerate triangles touch, fewer than
        /// three non-collinear markers (the alignment needs them), and, with
        /// <paramref name="requireAllPieces"/>, a source piece without a marker (without it, such a
        /// piece is left out of the transfer).
        /// </summary>
        public static void Validate(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles, MarkerSet markers, string file,
                                    bool requireAllPieces = false)
        {
            var problems = markers.Validate(source.Length, target.Length);
            if (problems.Count > 0)
                throw new MarkerException(file, 0, string.Join("; ", problems) + MarkerCheck.OutOfRangeHint(markers, source.Length, target.Length));
            var sourceValid = ValidTriangles(source, sourceTriangles);
            var targetValid = ValidTriangles(target, targetTriangles);
            var onSource = Touched(source.Length, sourceTriangles, sourceValid);
            var onTarget = Touched(target.Length, targetTriangles, targetValid);
            for (int i = 0; i < markers.Pairs.Count; i++)
            {
                var p = markers.Pairs[i];
                if (!onSource[p.Source])
                    problems.Add($"pair {i + 1}: source vertex {p.Source} lies on no usable triangle (only degenerate ones, or none)");
                if (!onTarget[p.Target])
                    problems.Add($"pair {i + 1}: target vertex {p.Target} lies on no usable triangle (only degenerate ones, or none)");
            }
            if (problems.Count > 0) throw new MarkerException(file, 0, string.Join("; ", problems));
            if (markers.Pairs.Count < 3)
                throw new MarkerException(file, 0, $"{markers.Pairs.Count} marker pair(s): at least 3, not on one line, are needed to align the meshes (a few dozen give a good correspondence)");
            if (!SpanAPlane(markers.Pairs.Select(p => source[p.Source]).ToList()))
                throw new MarkerException(file, 0, "the markers lie on one line on the source: the alignment needs at least 3 markers not on one line");
            if (!requireAllPieces) return;
            var piece = MeshAdjacency.Pieces(source.Length, sourceTriangles, sourceValid, out int pieces);
            var marked = new bool[pieces];
            foreach (var p in markers.Pairs) if (piece[p.Source] >= 0) marked[piece[p.Source]] = true;
            var unmarked = Enumerable.Range(0, pieces).Where(k => !marked[k]).ToList();
            if (unmarked.Count > 0)
            {
                var examples = unmarked.Take(5).Select(k => Array.IndexOf(piece, k)).ToList();
                throw new MarkerException(file, 0,
                    $"{markers.Pairs.Count} markers for a source of {pieces} connected pieces: {unmarked.Count} piece(s) have none " +
                    $"(for example the pieces of source vertices {string.Join(", ", examples)}); every piece needs at least one marker, or transfer only the pieces that have one");
            }
        }

        static bool[] Touched(int n, int[] tri, bool[] valid)
        {
            var on = new bool[n];
            for (int t = 0; t < valid.Length; t++)
                if (valid[t]) for (int k = 0; k < 3; k++) on[tri[3 * t + k]] = true;
            return on;
        }

        static bool SpanAPlane(List<Vec3> p)
        {
            double scale = Bounds.Diagonal(p);
            if (!(scale > 0)) return false;
            for (int i = 1; i < p.Count; i++)
                for (int j = i + 1; j < p.Count; j++)
                    if (Vec3.Cross(p[i] - p[0], p[j] - p[0]).Length > 1e-6 * scale * scale) return true;
            return false;
        }
    }

    /// <summary>Identifies a mesh's topology, so that a saved map is not applied to other meshes.</summary>
    public readonly struct MeshFingerprint : IEquatable<MeshFingerprint>
    {
        public readonly int Vertices;
        public readonly int Triangles;
        public readonly ulong Hash;

        public MeshFingerprint(int vertices, int triangles, ulong hash) { Vertices = vertices; Triangles = triangles; Hash = hash; }

        /// <summary>FNV-1a over the triangle indices.</summary>
        public static MeshFingerprint Of(int vertexCount, int[] triangles)
        {
            ulong h = 14695981039346656037UL;
            foreach (int i in triangles)
            {
                h ^= (uint)i;
                h *= 1099511628211UL;
            }
            return new MeshFingerprint(vertexCount, triangles.Length / 3, h);
        }

        public string HashHex => Hash.ToString("x16", System.Globalization.CultureInfo.InvariantCulture);
        public bool Equals(MeshFingerprint o) => Vertices == o.Vertices && Triangles == o.Triangles && Hash == o.Hash;
        public override bool Equals(object obj) => obj is MeshFingerprint f && Equals(f);
        public override int GetHashCode() => HashCode.Combine(Vertices, Triangles, Hash);
    }
}
