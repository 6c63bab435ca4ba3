using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Adds single-frame blendshapes to a mesh that may already have some (a Unity mesh target:
    /// an artist's rigged head with its own shapes). A shape with one of the new names is
    /// replaced in place (same index, only the new frame); every other shape is kept with all its
    /// frames, normals and tangents. Unity cannot remove one blendshape, and adding a frame to an
    /// existing name appends a frame, so replacing means clearing them all and adding them back.
    /// </summary>
    public static class BlendShapeMerge
    {
        /// <summary>The names among <paramref name="names"/> that <paramref name="mesh"/> already has
        /// (they would be replaced), in the mesh's order.</summary>
        public static List<string> Existing(Mesh mesh, IEnumerable<string> names)
        {
            var result = new List<string>();
            if (mesh == null) return result;
            var wanted = new HashSet<string>(names);
            for (int i = 0; i < mesh.blendShapeCount; i++)
            {
                string n = mesh.GetBlendShapeName(i);
                if (wanted.Contains(n)) result.Add(n);
            }
            return result;
        }

        /// <summary>Adds (or replaces) shape <c>names[i]</c> with one frame at <paramref name="frameWeight"/>.</summary>
        public static void Apply(Mesh mesh, IReadOnlyList<string> names, IReadOnlyList<Vector3[]> deltaVertices,
                                 IReadOnlyList<Vector3[]> deltaNormals, float frameWeight)
        {
            var byName = new Dictionary<string, int>();
            for (int i = 0; i < names.Count; i++) byName[names[i]] = i;
            if (Existing(mesh, names).Count == 0)
            {
                for (int i = 0; i < names.Count; i++) mesh.AddBlendShapeFrame(names[i], frameWeight, deltaVertices[i], deltaNormals[i], null);
                return;
            }

            // Read every kept shape's frames before clearing (Unity meshes have no per-shape remove).
            int n = mesh.vertexCount;
            var kept = new List<(string name, List<(float w, Vector3[] v, Vector3[] nrm, Vector3[] tan)> frames)>();
            for (int s = 0; s < mesh.blendShapeCount; s++)
            {
                string name = mesh.GetBlendShapeName(s);
                var frames = new List<(float, Vector3[], Vector3[], Vector3[])>();
                if (!byName.ContainsKey(name))
                    for (int f = 0; f < mesh.GetBlendShapeFrameCount(s); f++)
                    {
                        var v = new Vector3[n];
                        var nrm = new Vector3[n];
                        var tan = new Vector3[n];
                        mesh.GetBlendShapeFrameVertices(s, f, v, nrm, tan);
                        frames.Add((mesh.GetBlendShapeFrameWeight(s, f), v, nrm, tan));
                    }
                kept.Add((name, frames));
            }
            mesh.ClearBlendShapes();
            var added = new HashSet<string>();
            foreach (var (name, frames) in kept)
            {
                if (byName.TryGetValue(name, out int i))
                {
                    if (added.Add(name)) mesh.AddBlendShapeFrame(name, frameWeight, deltaVertices[i], deltaNormals[i], null);
                }
                else foreach (var (w, v, nrm, tan) in frames) mesh.AddBlendShapeFrame(name, w, v, nrm, tan);
            }
            for (int i = 0; i < names.Count; i++)
                if (added.Add(names[i])) mesh.AddBlendShapeFrame(names[i], frameWeight, deltaVertices[i], deltaNormals[i], null);
        }
    }
}
