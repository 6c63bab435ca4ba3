using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Correspondence markers between a source and a target face of different topology, as an
    /// asset: the two meshes (OBJ assets or Unity meshes) and the vertex pairs. Indices are OBJ
    /// position indices (the file's vertex order), the same as the command line's marker file.
    /// </summary>
    [CreateAssetMenu(menuName = "Expression Basis/Correspondence Markers", fileName = "CorrespondenceMarkers", order = 400)]
    public sealed class CorrespondenceMarkers : ScriptableObject
    {
        [SerializeField] Object sourceMesh;
        [SerializeField] Object targetMesh;
        [SerializeField] List<MarkerPair> pairs = new List<MarkerPair>();

        public Object SourceMesh { get => sourceMesh; set => sourceMesh = value; }
        public Object TargetMesh { get => targetMesh; set => targetMesh = value; }
        public IReadOnlyList<MarkerPair> Pairs => pairs;

        public void Add(MarkerPair pair) => pairs.Add(pair);
        public void RemoveAt(int index) => pairs.RemoveAt(index);
        public void Clear() => pairs.Clear();

        public List<string> Validate(int sourceVertexCount, int targetVertexCount) =>
            MarkerValidation.Problems(pairs, sourceVertexCount, targetVertexCount);

        public string ToJson() => MarkerJson.Write(pairs);

        /// <summary>Replaces the pairs with a marker file's; <paramref name="file"/> names it in errors.
        /// Nothing changes when the file is bad.</summary>
        public void LoadJson(string json, string file)
        {
            var read = MarkerJson.Read(json, file);
            pairs.Clear();
            pairs.AddRange(read);
        }
    }
}
