using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Tests
{
    /// <summary>Cutting meshes apart and putting them together, for tests of pieces and coverage.</summary>
    public static class SubMesh
    {
        /// <summary>The faces of a mesh as position-index arrays.</summary>
        public static List<int[]> Faces(ObjMesh mesh) =>
            Enumerable.Range(0, mesh.FaceCount)
                      .Select(f => Enumerable.Range(mesh.FaceStart[f], mesh.FaceStart[f + 1] - mesh.FaceStart[f]).Select(c => mesh.CornerPosition[c]).ToArray())
                      .ToList();

        /// <summary>The faces that <paramref name="keep"/> accepts and the vertices they use,
        /// renumbered in their order: old index → new index in <paramref name="newIndex"/> (−1: dropped).</summary>
        public static ObjMesh Cut(ObjMesh mesh, Func<int[], bool> keep, string name, out int[] newIndex)
        {
            var faces = Faces(mesh).Where(keep).ToList();
            newIndex = Enumerable.Repeat(-1, mesh.VertexCount).ToArray();
            var positions = new List<Vec3>();
            var used = new bool[mesh.VertexCount];
            foreach (var f in faces) foreach (int v in f) used[v] = true;
            for (int v = 0; v < mesh.VertexCount; v++)
                if (used[v]) { newIndex[v] = positions.Count; positions.Add(mesh.Positions[v]); }
            var map = newIndex;
            return ObjMesh.FromFaces(name, positions, faces.Select(f => f.Select(v => map[v]).ToArray()).ToList());
        }

        /// <summary>Positions of the kept vertices, in their new order.</summary>
        public static Vec3[] Select(Vec3[] positions, int[] newIndex)
        {
            var r = new Vec3[newIndex.Count(i => i >= 0)];
            for (int v = 0; v < newIndex.Length; v++) if (newIndex[v] >= 0) r[newIndex[v]] = positions[v];
            return r;
        }

        /// <summary>The mesh with a closed box (6 quads, 8 vertices) appended: a separate piece.
        /// Its vertices are the last 8.</summary>
        public static ObjMesh WithBox(ObjMesh mesh, Vec3 center, Vec3 halfSize, string name)
        {
            var positions = mesh.Positions.ToList();
            var faces = Faces(mesh);
            int b = positions.Count;
            for (int i = 0; i < 8; i++)
                positions.Add(center + new Vec3((i & 1) != 0 ? halfSize.X : -halfSize.X, (i & 2) != 0 ? halfSize.Y : -halfSize.Y, (i & 4) != 0 ? halfSize.Z : -halfSize.Z));
            // Outward-facing quads (counter-clockwise seen from outside).
            faces.Add(new[] { b + 0, b + 2, b + 3, b + 1 }); // −z
            faces.Add(new[] { b + 4, b + 5, b + 7, b + 6 }); // +z
            faces.Add(new[] { b + 0, b + 1, b + 5, b + 4 }); // −y
            faces.Add(new[] { b + 2, b + 6, b + 7, b + 3 }); // +y
            faces.Add(new[] { b + 0, b + 4, b + 6, b + 2 }); // −x
            faces.Add(new[] { b + 1, b + 3, b + 7, b + 5 }); // +x
            return ObjMesh.FromFaces(name, positions, faces);
        }
    }
}
