using System.Collections.Generic;
using System.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Samples
{
    /// <summary>The ICT Face Model's 68 facial landmarks (vertex_indices.json, key
    /// <c>idx_to_landmark_verts</c>, iBUG-68 order) as a template's named landmarks.</summary>
    public static class IctLandmarks
    {
        public const string File = "vertex_indices.json";

        public static LandmarkSet Read(string ictFolder)
        {
            var path = Path.Combine(ictFolder, File);
            if (!System.IO.File.Exists(path)) throw new InputException($"{ictFolder}: no {File}: not the ICT Face Model folder");
            object root;
            try { root = JsonReader.Parse(System.IO.File.ReadAllText(path), out _); }
            catch (JsonException e) { throw new InputException($"{path}:{e.Line}: not valid JSON: {e.Message}"); }
            if (!(root is Dictionary<string, object> o) || !o.TryGetValue("idx_to_landmark_verts", out var value) || !(value is List<object> list))
                throw new InputException($"{path}: no \"idx_to_landmark_verts\" array");
            if (list.Count != Ibug68.Names.Length)
                throw new InputException($"{path}: \"idx_to_landmark_verts\" has {list.Count} entries, not the {Ibug68.Names.Length} of the iBUG-68 order");
            var set = new LandmarkSet();
            for (int i = 0; i < list.Count; i++)
            {
                if (!(list[i] is double d) || d != System.Math.Floor(d) || d < 0 || d > int.MaxValue)
                    throw new InputException($"{path}: \"idx_to_landmark_verts\" entry {i + 1} is not a 0-based vertex index");
                set.Landmarks.Add(new Landmark(Ibug68.Names[i], (int)d));
            }
            return set;
        }
    }
}
