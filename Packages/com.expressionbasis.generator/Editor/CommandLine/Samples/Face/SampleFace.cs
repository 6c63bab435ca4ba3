using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The project's built-in sample, made by code: a head with a neck, eye sockets, eyeballs as
    /// separate pieces, upper and lower eyelids that close over them, a nose, parted lips with the
    /// inside of the mouth behind them, a chin and a jaw line; 24 expressions
    /// (<see cref="SampleFaceExpressions"/>); and two other characters to transfer them to (same
    /// topology, and another tessellation with <see cref="SampleFaceMarkers"/>). About 5,000 vertices.
    /// </summary>
    public static class SampleFace
    {
        public static IReadOnlyList<string> ExpressionNames => SampleFaceExpressions.Names;

        /// <summary>The face of the given proportions, with what its expressions need to know.</summary>
        public static SampleFaceMesh Build(SampleFaceProportions p)
        {
            var m = new SampleFaceMesh(p);
            SampleFaceHead.Add(m);
            SampleFaceEyes.AddEyeballs(m);
            SampleFaceMouth.Add(m);
            return m;
        }

        public static ObjMesh Neutral(SampleFaceMesh m, string name) =>
            ObjMesh.FromFaces(name, m.Vertices.Select(v => v.Position).ToList(), m.Faces, m.TexCoords, m.FaceTexCoords);

        public static ObjMesh Neutral(SampleFaceProportions p, string name) => Neutral(Build(p), name);

        /// <summary>The face's positions in one of <see cref="ExpressionNames"/>.</summary>
        public static Vec3[] Expression(SampleFaceMesh m, string expression)
        {
            var d = SampleFaceExpressions.Displacement(m, expression);
            var p = new Vec3[d.Length];
            for (int i = 0; i < p.Length; i++) p[i] = m.Vertices[i].Position + d[i];
            return p;
        }
    }
}
