using System;
using ExpressionBasis.Correspondence;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Which meshes a marker asset's indices refer to: for each side, the asset path and the
    /// core's <see cref="MeshFingerprint"/> (vertex count, triangle count and a hash of the
    /// triangles, in the index space the markers use: an OBJ file's positions, or a Unity mesh's
    /// vertices welded by position). An OBJ asset and a scene instance of the same model have the
    /// same path and often the same counts, but Unity's importer welds and reorders the vertices,
    /// so their fingerprints differ: markers placed on one are refused for the other.
    /// </summary>
    public sealed class MarkerMeshes
    {
        public string SourcePath;
        public MeshFingerprint Source;
        public string TargetPath;
        public MeshFingerprint Target;

        /// <summary>Why markers made for these meshes cannot be used with <paramref name="source"/>
        /// and <paramref name="target"/> (the meshes Generate is given, named by their paths), or
        /// null when they were made for them.</summary>
        public string Mismatch(string sourcePath, MeshFingerprint source, string targetPath, MeshFingerprint target)
        {
            if (!Source.Equals(source))
                return $"they were placed on the source {Describe(SourcePath, Source)}, but the source is {Describe(sourcePath, source)}: " +
                       "their indices would name other vertices. Place them again on this mesh (Window → Expression Basis Markers).";
            if (!Target.Equals(target))
                return $"they were placed on the target {Describe(TargetPath, Target)}, but the target is {Describe(targetPath, target)}: " +
                       "their indices would name other vertices (a scene instance of a model has Unity's imported, welded and reordered " +
                       "vertices, not the file's). Place them again on this mesh (Window → Expression Basis Markers).";
            return null;
        }

        /// <summary>The fingerprint of an OBJ file in the markers' index space (its positions and triangles).</summary>
        public static MeshFingerprint OfObjFile(string file)
        {
            var obj = ExpressionBasis.Meshes.ObjMesh.Read(file, keepLayout: false);
            return MeshFingerprint.Of(obj.VertexCount, obj.Triangles);
        }

        /// <summary>The fingerprint of a Unity mesh in the markers' index space (welded by position).</summary>
        public static MeshFingerprint OfMesh(UnityEngine.Mesh mesh) => OfWelded(MeshWelder.Weld(mesh));

        public static MeshFingerprint OfWelded(WeldedMesh welded) => MeshFingerprint.Of(welded.Positions.Length, welded.Triangles);

        static string Describe(string path, MeshFingerprint f) =>
            $"{(string.IsNullOrEmpty(path) ? "(a scene mesh)" : path)} ({f.Vertices} vertices, {f.Triangles} triangles, layout {f.HashHex})";
    }
}
