using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>What a finished <see cref="GenerateJob"/> hands to its sinks and its caller.</summary>
    public sealed class GenerateResult
    {
        public GenerateRequest Request { get; internal set; }
        /// <summary>The source neutral (positions and triangles; its layout is not kept).</summary>
        public ObjMesh SourceNeutral { get; internal set; }
        /// <summary>Each source expression's positions (the neutral's faces serve them all).</summary>
        public Vec3[][] SourceShapes { get; internal set; }
        public IReadOnlyList<string> ShapeNames => Request.ShapeNames;

        public Vec3[] TargetPositions { get; internal set; }
        public int[] TargetTriangles { get; internal set; }
        /// <summary>True when the target came from an OBJ file (<see cref="Target"/> is that file, layout kept).</summary>
        public bool TargetIsFile { get; internal set; }

        ObjMesh _target;
        /// <summary>The target as an OBJ: the file as read (faces, UVs, groups, comments), or, for an
        /// in-memory target, a plain one made from its triangles when a sink first asks.</summary>
        public ObjMesh Target
        {
            get
            {
                if (_target == null)
                {
                    var faces = new List<int[]>(TargetTriangles.Length / 3);
                    for (int t = 0; t + 2 < TargetTriangles.Length; t += 3)
                        faces.Add(new[] { TargetTriangles[t], TargetTriangles[t + 1], TargetTriangles[t + 2] });
                    _target = ObjMesh.FromFaces(Request.TargetMesh?.Name ?? "target", TargetPositions, faces);
                }
                return _target;
            }
            internal set => _target = value;
        }

        public TransferResult Transfer { get; internal set; }

        /// <summary>The correspondence used (different topologies: computed, cached or loaded); else null.</summary>
        public MeshCorrespondence Correspondence { get; internal set; }
        /// <summary>How well the markers fit one similarity (their residual, the worst pairs, any
        /// recognised mistake), when markers were used; else null.</summary>
        public MarkerCheck MarkerCheck { get; internal set; }
        /// <summary>What the correspondence cache did, when the request had one and markers were used.</summary>
        public CorrespondenceCacheUse? CacheUse { get; internal set; }
        /// <summary>Which pieces of the source are transferred and which left out, and which of the
        /// target's have a counterpart (different topologies); else null.</summary>
        public PieceSummary Pieces { get; internal set; }
        /// <summary>One sentence: how the correspondence was obtained; null for the same topology.</summary>
        public string CorrespondenceNote { get; internal set; }

        /// <summary>Wall-clock seconds of each phase, in the order they ran.</summary>
        public List<KeyValuePair<string, double>> Timings { get; } = new List<KeyValuePair<string, double>>();
        /// <summary>Bytes allocated in each phase (the keys of <see cref="Timings"/>), where the
        /// request's TransferOptions.AllocatedBytes gives a counter (`bench`); else empty.</summary>
        public List<KeyValuePair<string, long>> Allocations { get; } = new List<KeyValuePair<string, long>>();
        /// <summary>What the user should know about the result (also written to the log).</summary>
        public List<string> Warnings { get; } = new List<string>();
        /// <summary>Every file the sinks wrote.</summary>
        public List<string> WrittenFiles { get; } = new List<string>();
    }
}
