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

        PairView _view;

        public Object SourceMesh { get => sourceMesh; set => sourceMesh = value; }
        public Object TargetMesh { get => targetMesh; set => targetMesh = value; }
        /// <summary>The pairs as the core's <see cref="MarkerPair"/>, read through (no copy).</summary>
        public IReadOnlyList<MarkerPair> Pairs => _view ??= new PairView(this);

        public void Add(MarkerPair pair) => pairs.Add(pair);
        public void RemoveAt(int index) => pairs.RemoveAt(index);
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
