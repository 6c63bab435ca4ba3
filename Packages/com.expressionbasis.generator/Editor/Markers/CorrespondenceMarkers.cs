using System.Collections;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Correspondence markers between a source and a target face of different topology, as an
    /// asset: the two meshes (OBJ assets or Unity meshes) and the vertex pairs. Indices are OBJ
    /// position indices (the file's vertex order; for a Unity mesh, its vertices welded by
    /// position), the same as the command line's marker file. The data model, its validation and
    /// its JSON file are the core's <see cref="MarkerSet"/>; this only stores the pairs.
    /// </summary>
    [CreateAssetMenu(menuName = "Expression Basis/Correspondence Markers", fileName = "CorrespondenceMarkers", order = 400)]
    public sealed class CorrespondenceMarkers : ScriptableObject
    {
        [SerializeField] Object sourceMesh;
        [SerializeField] Object targetMesh;
        [SerializeField] List<SerializedMarkerPair> pairs = new List<SerializedMarkerPair>();
        // The meshes the indices refer to (MarkerMeshes), recorded when pairs are placed.
        [SerializeField] string madeForSourcePath;
        [SerializeField] int madeForSourceVertices = -1;
        [SerializeField] int madeForSourceTriangles;
        [SerializeField] ulong madeForSourceHash;
        [SerializeField] string madeForTargetPath;
        [SerializeField] int madeForTargetVertices = -1;
        [SerializeField] int madeForTargetTriangles;
        [SerializeField] ulong madeForTargetHash;

        PairView _view;

        public Object SourceMesh { get => sourceMesh; set => sourceMesh = value; }
        /// <summary>The target: an OBJ asset or a Mesh asset. A scene object (a GameObject or a
        /// renderer) is replaced by the Mesh asset it shows, since an asset cannot keep a reference
        /// to a scene object (Unity serializes it as missing); one whose mesh is not an asset
        /// either is refused (ArgumentException).</summary>
        public Object TargetMesh { get => targetMesh; set => targetMesh = AssetFor(value); }

        /// <summary>What <see cref="TargetMesh"/> stores for <paramref name="value"/>: itself when it
        /// is an asset, else the Mesh asset it shows; throws ArgumentException when there is none.</summary>
        public static Object AssetFor(Object value)
        {
            if (value == null || UnityEditor.EditorUtility.IsPersistent(value)) return value;
            var mesh = EditorTools.TargetResolver.MeshOf(value);
            if (mesh != null && UnityEditor.EditorUtility.IsPersistent(mesh)) return mesh;
            throw new System.ArgumentException($"{value.name} is not an asset and shows no Mesh asset: a marker asset can only refer to assets. " +
                                               "Use the model's OBJ or Mesh asset (or save the mesh as an asset first).");
        }
        /// <summary>The pairs as the core's <see cref="MarkerPair"/>, read through (no copy).</summary>
        public IReadOnlyList<MarkerPair> Pairs => _view ??= new PairView(this);

        /// <summary>The meshes (asset path and fingerprint) the pairs' indices refer to, or null when
        /// the asset does not record them (made before they were recorded, or only imported from a file).</summary>
        public MarkerMeshes MadeFor =>
            madeForSourceVertices < 0 || madeForTargetVertices < 0 ? null : new MarkerMeshes
            {
                SourcePath = madeForSourcePath,
                Source = new MeshFingerprint(madeForSourceVertices, madeForSourceTriangles, madeForSourceHash),
                TargetPath = madeForTargetPath,
                Target = new MeshFingerprint(madeForTargetVertices, madeForTargetTriangles, madeForTargetHash),
            };

        /// <summary>Records the meshes the pairs are placed on (the marker window, on each new pair).</summary>
        public void RecordMeshes(string sourcePath, MeshFingerprint source, string targetPath, MeshFingerprint target)
        {
            madeForSourcePath = sourcePath;
            madeForSourceVertices = source.Vertices;
            madeForSourceTriangles = source.Triangles;
            madeForSourceHash = source.Hash;
            madeForTargetPath = targetPath;
            madeForTargetVertices = target.Vertices;
            madeForTargetTriangles = target.Triangles;
            madeForTargetHash = target.Hash;
        }

        public void Add(MarkerPair pair) => pairs.Add(pair);
        public void RemoveAt(int index) => pairs.RemoveAt(index);
        public void SetAt(int index, MarkerPair pair) => pairs[index] = pair;
        public void Clear() => pairs.Clear();

        /// <summary>A copy of the pairs as the core's marker set, for validation, files and the correspondence.</summary>
        public MarkerSet ToMarkerSet()
        {
            var set = new MarkerSet();
            foreach (var p in pairs) set.Pairs.Add(p.ToCore());
            return set;
        }

        /// <summary>Replaces the pairs with those of <paramref name="set"/>.</summary>
        public void SetPairs(MarkerSet set)
        {
            pairs.Clear();
            foreach (var p in set.Pairs) pairs.Add(p);
        }

        /// <summary>Out-of-range indices and duplicates, by pair number (the core's <see cref="MarkerSet.Validate"/>).</summary>
        public List<string> Validate(int sourceVertexCount, int targetVertexCount) =>
            ToMarkerSet().Validate(sourceVertexCount, targetVertexCount);

        /// <summary>The command line's marker file, exactly as the core writes it.</summary>
        public string ToJson() => ToMarkerSet().ToJson();

        /// <summary>Replaces the pairs with a marker file's; <paramref name="file"/> names it in
        /// errors (<see cref="MarkerException"/> with the line). Nothing changes when the file is bad.</summary>
        public void LoadJson(string json, string file) => SetPairs(MarkerSet.Parse(json, file));

        sealed class PairView : IReadOnlyList<MarkerPair>
        {
            readonly CorrespondenceMarkers _owner;
            public PairView(CorrespondenceMarkers owner) { _owner = owner; }
            public int Count => _owner.pairs.Count;
            public MarkerPair this[int index] => _owner.pairs[index].ToCore();
            public IEnumerator<MarkerPair> GetEnumerator()
            {
                for (int i = 0; i < _owner.pairs.Count; i++) yield return _owner.pairs[i].ToCore();
            }
            IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();
        }
    }
}
