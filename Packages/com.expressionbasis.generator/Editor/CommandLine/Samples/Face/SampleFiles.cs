using System.IO;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The sample's files, as `expression-basis generate` (no arguments) and the Unity sample
    /// write them: the source face's neutral and expressions, a target of other proportions on the
    /// same topology, and a target of another tessellation with the markers that relate it to the source.
    /// </summary>
    public static class SampleFiles
    {
        public const string SourceNeutral = "source_neutral.obj";
        public const string SourceExpressions = "source_expressions";
        public const string TargetNeutral = "target_neutral.obj";
        public const string OtherTargetNeutral = "other_topology_target.obj";
        public const string OtherTargetMarkers = "other_topology_markers.json";
        /// <summary>The source face's landmarks (the markers' source vertices, named), for
        /// `suggest-markers`: what a template brings so that markers can be suggested.</summary>
        public const string SourceLandmarks = "source_landmarks.json";

        public static void Write(string folder)
        {
            var source = SampleFace.Build(SampleFaceProportions.Source);
            var neutral = SampleFace.Neutral(source, "source_neutral");
            Obj(Path.Combine(folder, SourceNeutral), neutral, neutral.Positions);
            foreach (var e in SampleFace.ExpressionNames)
                Obj(Path.Combine(folder, SourceExpressions, e + ".obj"), SampleFace.Neutral(source, e), SampleFace.Expression(source, e));
            var target = SampleFace.Neutral(SampleFaceProportions.Target, "target_neutral");
            Obj(Path.Combine(folder, TargetNeutral), target, target.Positions);
            var other = SampleFace.Build(SampleFaceProportions.OtherTopology);
            var otherMesh = SampleFace.Neutral(other, "other_topology_target");
            Obj(Path.Combine(folder, OtherTargetNeutral), otherMesh, otherMesh.Positions);
            var markers = SampleFaceMarkers.Between(source, other);
            AtomicFile.WriteAllText(Path.Combine(folder, OtherTargetMarkers), markers.ToJson());
            // The landmarks on the skin only (not the pupils): a target may have no eyeballs of its own.
            // Sparse, as landmarks are: none closer than 2% of the face's size to another (the
            // markers' double rings around the eyes and the mouth are for the correspondence).
            var kept = new System.Collections.Generic.List<Correspondence.MarkerPair>();
            double spacing = 0.02 * Geometry.Bounds.Diagonal(neutral.Positions);
            foreach (var q in markers.Pairs)
            {
                if (q.Source == source.EyeballFirst[0] || q.Source == source.EyeballFirst[1]) continue;
                if (kept.Exists(k => (neutral.Positions[k.Source] - neutral.Positions[q.Source]).Length < spacing)) continue;
                kept.Add(q);
            }
            var skin = new Correspondence.MarkerSet(kept);
            AtomicFile.WriteAllText(Path.Combine(folder, SourceLandmarks), Landmarks(neutral.Positions, skin).ToJson());
        }

        /// <summary>The markers' source vertices as named landmarks: a point and its mirror image
        /// across the face's midline (x = 0) share a number and are told apart by _L (x &gt; 0, the
        /// face's left) and _R, which is how the pose search tells the face from its mirror image.</summary>
        static Landmarks.LandmarkSet Landmarks(System.Collections.Generic.IReadOnlyList<Geometry.Vec3> p, Correspondence.MarkerSet markers)
        {
            int n = markers.Pairs.Count;
            double size = Geometry.Bounds.Diagonal(System.Linq.Enumerable.ToArray(p));
            var names = new string[n];
            int number = 0;
            for (int i = 0; i < n; i++)
            {
                if (names[i] != null) continue;
                var a = p[markers.Pairs[i].Source];
                number++;
                if (System.Math.Abs(a.X) < 1e-3 * size) { names[i] = $"sample_{number:00}"; continue; }
                int mirror = -1;
                double best = 1e-3 * size;
                for (int j = 0; j < n; j++)
                {
                    if (j == i || names[j] != null) continue;
                    var b = p[markers.Pairs[j].Source];
                    double d = (new Geometry.Vec3(-b.X, b.Y, b.Z) - a).Length;
                    if (d < best) { best = d; mirror = j; }
                }
                names[i] = $"sample_{number:00}_{(a.X > 0 ? "L" : "R")}";
                if (mirror >= 0) names[mirror] = $"sample_{number:00}_{(a.X > 0 ? "R" : "L")}";
            }
            var set = new Landmarks.LandmarkSet();
            for (int i = 0; i < n; i++) set.Landmarks.Add(new Landmarks.Landmark(names[i], markers.Pairs[i].Source));
            return set;
        }

        static void Obj(string path, ObjMesh mesh, System.Collections.Generic.IReadOnlyList<Geometry.Vec3> positions) =>
            AtomicFile.WriteAllText(path, MeshToString.Write(mesh, positions));
    }
}
