using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Meshes
{
    /// <summary>What a line of the original file was, so that <see cref="MeshToString"/> can write
    /// the file back with new positions and everything else as it was.</summary>
    public enum ObjLineKind { Verbatim, Position, Normal }

    public readonly struct ObjLine
    {
        public readonly ObjLineKind Kind;
        /// <summary>Index into Positions or Normals for those kinds.</summary>
        public readonly int Index;
        /// <summary>The whole line for Verbatim; for Position, what followed x y z (a w or vertex
        /// colours), or null.</summary>
        public readonly string Text;

        public ObjLine(ObjLineKind kind, int index, string text) { Kind = kind; Index = index; Text = text; }
    }

    /// <summary>
    /// A polygon mesh as an OBJ file holds it. Position indices define the topology: UV and
    /// normal seams do not split vertices, so vertex i is the i-th <c>v</c> line. Faces are kept
    /// as written (quads stay quads); <see cref="Triangles"/> is their fan split, used by the math
    /// only.
    /// </summary>
    public sealed class ObjMesh
    {
        /// <summary>The file this came from (or a name given to the reader), for messages.</summary>
        public string Name { get; internal set; }

        public Vec3[] Positions { get; internal set; }
        /// <summary>(u, v) pairs, flat: TexCoords[2 i], TexCoords[2 i + 1].</summary>
        public double[] TexCoords { get; internal set; }
        public Vec3[] Normals { get; internal set; }

        /// <summary>Face f has corners FaceStart[f] .. FaceStart[f + 1] − 1.</summary>
        public int[] FaceStart { get; internal set; }
        public int[] CornerPosition { get; internal set; }
        /// <summary>UV index per corner, −1 where the face gave none.</summary>
        public int[] CornerTexCoord { get; internal set; }
        /// <summary>Normal index per corner, −1 where the face gave none.</summary>
        public int[] CornerNormal { get; internal set; }
        /// <summary>The 1-based line of each face, for messages about it.</summary>
        public int[] FaceLine { get; internal set; }
        /// <summary>The material (index into <see cref="Materials"/>) of each face, −1 for none.</summary>
        public int[] FaceMaterial { get; internal set; }
        public string[] Materials { get; internal set; }
        /// <summary>The group (index into <see cref="Groups"/>: the last <c>g</c> or <c>o</c>
        /// statement before the face, as written) of each face, −1 for none.</summary>
        public int[] FaceGroup { get; internal set; }
        public string[] Groups { get; internal set; }

        /// <summary>Fan triangulation of the faces, three position indices per triangle.</summary>
        public int[] Triangles { get; internal set; }
        /// <summary>The face each triangle came from.</summary>
        public int[] TriangleFace { get; internal set; }

        /// <summary>Every line of the file in order, when the reader was asked to keep it.</summary>
        public IReadOnlyList<ObjLine> Layout { get; internal set; }

        public int VertexCount => Positions.Length;
        public int FaceCount => FaceStart.Length - 1;
        public int TriangleCount => Triangles.Length / 3;

        /// <summary>Reads an OBJ file; throws <see cref="ObjFormatException"/> naming file and line,
        /// also for a vertex whose coordinates the solve cannot carry (<see cref="CoordinateRange"/>).</summary>
        public static ObjMesh Read(string path, bool keepLayout = true) => ObjReader.ReadFile(path, keepLayout);

        /// <summary>Only the vertex positions of an OBJ file, read and checked as <see cref="Read"/>
        /// reads and checks the whole mesh (the same errors), without the arrays a source
        /// expression does not need.</summary>
        public static Geometry.Vec3[] ReadPositions(string path) => ObjReader.ReadPositions(path, null);

        /// <summary>Parses OBJ text; <paramref name="name"/> is used in messages. Any finite
        /// coordinate is accepted (text built in code round-trips every double); files, the input
        /// path, are read by <see cref="Read"/>, which also checks <see cref="CoordinateRange"/>.</summary>
        public static ObjMesh Parse(string text, string name, bool keepLayout = true) => ObjReader.Parse(text, name, keepLayout);

        /// <summary>A copy sharing everything but the positions (which are copied).</summary>
        public ObjMesh WithPositions(IReadOnlyList<Vec3> positions)
        {
            var copy = (ObjMesh)MemberwiseClone();
            var p = new Vec3[positions.Count];
            for (int i = 0; i < p.Length; i++) p[i] = positions[i];
            copy.Positions = p;
            return copy;
        }

        /// <summary>Builds a mesh from positions and polygon faces (0-based position indices), as
        /// the procedural sample and tests do.</summary>
        public static ObjMesh FromFaces(string name, IReadOnlyList<Vec3> positions, IReadOnlyList<int[]> faces,
                                        IReadOnlyList<double> texCoords = null, IReadOnlyList<int[]> faceTexCoords = null)
        {
            var b = new ObjMeshBuilder(name);
            foreach (var p in positions) b.AddPosition(p);
            if (texCoords != null) for (int i = 0; i + 1 < texCoords.Count; i += 2) b.AddTexCoord(texCoords[i], texCoords[i + 1]);
            for (int f = 0; f < faces.Count; f++)
                b.AddFace(faces[f], faceTexCoords?[f], null, 0);
            return b.Build(null);
        }
    }
}
