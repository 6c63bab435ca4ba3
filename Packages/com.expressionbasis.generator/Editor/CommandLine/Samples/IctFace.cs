using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The ICT face part (vertices 0–9408) and a copy of it with another tessellation, for the
    /// different-topology tests and benchmark: every quad split along its other diagonal and the
    /// vertices renumbered, so no triangle and (almost) no index is shared, while the truth is
    /// known at every vertex. Optionally moved into another frame.
    /// </summary>
    public static class IctFace
    {
        public const int FaceVertexCount = 9409;

        /// <summary>The face piece of a full ICT mesh: its first 9,409 vertices and the faces among them.</summary>
        public static ObjMesh Extract(ObjMesh full, string name)
        {
            var positions = full.Positions.Take(FaceVertexCount).ToList();
            var faces = new List<int[]>();
            for (int f = 0; f < full.FaceCount; f++)
            {
                var face = new int[full.FaceStart[f + 1] - full.FaceStart[f]];
                for (int k = 0; k < face.Length; k++) face[k] = full.CornerPosition[full.FaceStart[f] + k];
                if (face.All(v => v < FaceVertexCount)) faces.Add(face);
            }
            return ObjMesh.FromFaces(name, positions, faces);
        }

        public static Vec3[] ExtractPositions(Vec3[] full) => full.Take(FaceVertexCount).ToArray();

        /// <summary>The face with quads split the other way and vertices renumbered (seeded):
        /// new index = permutation[old index].</summary>
        public static ObjMesh Retessellate(ObjMesh face, int seed, out int[] permutation)
        {
            int n = face.VertexCount;
            permutation = Enumerable.Range(0, n).ToArray();
            var random = new Random(seed);
            for (int i = n - 1; i > 0; i--)
            {
                int j = random.Next(i + 1);
                (permutation[i], permutation[j]) = (permutation[j], permutation[i]);
            }
            var positions = new Vec3[n];
            for (int v = 0; v < n; v++) positions[permutation[v]] = face.Positions[v];
            var faces = new List<int[]>();
            for (int f = 0; f < face.FaceCount; f++)
            {
                int a = face.FaceStart[f], count = face.FaceStart[f + 1] - a;
                var c = new int[count];
                for (int k = 0; k < count; k++) c[k] = permutation[face.CornerPosition[a + k]];
                if (count == 4)
                {
                    faces.Add(new[] { c[0], c[1], c[3] });
                    faces.Add(new[] { c[1], c[2], c[3] });
                }
                else faces.Add(c);
            }
            return ObjMesh.FromFaces("retessellated", positions, faces);
        }

        public static Vec3[] Permute(Vec3[] p, int[] permutation)
        {
            var r = new Vec3[p.Length];
            for (int v = 0; v < p.Length; v++) r[permutation[v]] = p[v];
            return r;
        }

        /// <summary>The 68 facial landmarks of vertex_indices.json as markers (source index → target index).</summary>
        public static MarkerSet Landmarks(string ictFolder, int[] permutation)
        {
            var json = JsonReader.Parse(File.ReadAllText(Path.Combine(ictFolder, "vertex_indices.json")), out _) as Dictionary<string, object>;
            var list = (List<object>)json["idx_to_landmark_verts"];
            var set = new MarkerSet();
            for (int i = 0; i < list.Count; i++)
            {
                int v = (int)(double)list[i];
                set.Pairs.Add(new MarkerPair(v, permutation == null ? v : permutation[v], "landmark " + i));
            }
            return set;
        }
    }
}
