using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>
    /// Targets for the marker suggestion, made from the ICT Face Model as the different-topology
    /// tests make theirs (<see cref="IctCorrespondenceTests"/>, <see cref="IctMarkerCheckTests"/>,
    /// <see cref="IctPieceTests"/>): the face template (vertices 0–9408) with its 68 landmarks, and
    /// a target re-tessellated, renumbered and moved into metres, Z-up, whose true landmark vertices
    /// and expressions are known.
    /// </summary>
    public sealed class SuggestCase
    {
        public string Name;
        public ObjMesh Source;
        public LandmarkSet Landmarks;
        public List<Vec3[]> SourceShapes;
        public Vec3[] Target;
        public int[] TargetTriangles;
        /// <summary>Each landmark's true target vertex.</summary>
        public int[] TrueTargets;
        /// <summary>Each shape's truth on the target, for the transfer's error.</summary>
        public List<Vec3[]> Truth;
        /// <summary>Target vertices the truth covers (the face's, on a whole head).</summary>
        public int[] Measured;
        public Func<Vec3, Vec3> Frame;

        public MarkerSet TrueMarkers => new MarkerSet(Landmarks.Landmarks.Select((l, i) => new MarkerPair(l.Vertex, TrueTargets[i], l.Name)));

        public static readonly string[] ShapeNames = { "jawOpen", "mouthSmile_L", "eyeBlink_R", "browInnerUp_L", "mouthPucker", "cheekPuff_R" };

        /// <summary>Metres, Z-up, elsewhere (as the existing ICT tests).</summary>
        public static Vec3 ZUpMetres(Vec3 p) => 0.01 * (new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0) * p) + new Vec3(0.3, -0.2, 1.1);

        static readonly Dictionary<string, SuggestCase> Cache = new Dictionary<string, SuggestCase>();

        /// <summary>"face": the ICT face re-tessellated; "identity": a seeded identity mix re-tessellated
        /// (truth: the same-topology transfer onto it); "head": the whole head re-tessellated, the face template onto it.</summary>
        public static SuggestCase Get(string name, Func<Vec3, Vec3> frame = null)
        {
            frame ??= ZUpMetres;
            string key = name + (frame == ZUpMetres ? "" : "#" + frame.GetHashCode());
            lock (Cache) { if (Cache.TryGetValue(key, out var cached)) return cached; }
            var ict = SharedData.IctOrIgnore();
            var full = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var face = IctFace.Extract(full, "face");
            var fullShapes = ShapeNames.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var faceShapes = fullShapes.Select(IctFace.ExtractPositions).ToList();
            var c = new SuggestCase { Name = name, Source = face, Landmarks = IctLandmarks.Read(ict), SourceShapes = faceShapes, Frame = frame };
            ObjMesh retessellated;
            int[] permutation;
            List<Vec3[]> truthBefore;
            if (name == "face")
            {
                retessellated = IctFace.Retessellate(face, 7, out permutation);
                truthBefore = faceShapes;
            }
            else if (name == "identity")
            {
                var person = IctFace.Extract(IctTarget.Build(ict), "person");
                retessellated = IctFace.Retessellate(person, 7, out permutation);
                var reference = DeformationTransfer.Run(new TransferInput
                {
                    SourceNeutral = face.Positions, SourceTriangles = face.Triangles, SourceShapes = faceShapes,
                    TargetNeutral = person.Positions, TargetTriangles = person.Triangles,
                });
                truthBefore = reference.Shapes.ToList();
            }
            else if (name == "head")
            {
                retessellated = IctFace.Retessellate(full, 11, out permutation);
                truthBefore = fullShapes;
            }
            else throw new ArgumentException(name);
            c.Target = retessellated.Positions.Select(frame).ToArray();
            c.TargetTriangles = retessellated.Triangles;
            c.TrueTargets = c.Landmarks.Landmarks.Select(l => permutation[l.Vertex]).ToArray();
            c.Truth = truthBefore.Select(s => IctFace.Permute(s, permutation).Select(frame).ToArray()).ToList();
            c.Measured = Enumerable.Range(0, IctFace.FaceVertexCount).Select(v => permutation[v]).ToArray();
            lock (Cache) Cache[key] = c;
            return c;
        }

        /// <summary>Mean over shapes of the mean deviation from the truth on the measured vertices ÷ each shape's largest displacement.</summary>
        public double TransferError(MarkerSet markers, out MeshCorrespondence correspondence)
        {
            correspondence = MeshCorrespondence.Compute(Source.Positions, Source.Triangles, Target, TargetTriangles, markers, "markers");
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = Source.Positions, SourceTriangles = Source.Triangles, SourceShapes = SourceShapes,
                TargetNeutral = Target, TargetTriangles = TargetTriangles,
            }.Through(correspondence));
            double sum = 0;
            for (int e = 0; e < SourceShapes.Count; e++)
            {
                var truth = Truth[e];
                var shape = result.Shapes[e];
                double largest = Measured.Max(v => (truth[v] - Target[v]).Length);
                sum += Measured.Average(v => (shape[v] - truth[v]).Length) / largest;
            }
            return sum / SourceShapes.Count;
        }
    }
}
