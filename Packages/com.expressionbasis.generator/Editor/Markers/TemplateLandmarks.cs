using System;
using System.Collections.Generic;
using ExpressionBasis.Landmarks;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// A template's landmarks (named source vertices, OBJ position indices) as an asset, imported
    /// from the command line's landmarks file (<c>expression-basis landmarks --from-ict</c>) with
    /// the core's reader; the marker tool's <b>Suggest markers</b> proposes each on the target.
    /// </summary>
    [CreateAssetMenu(menuName = "Expression Basis/Template Landmarks", fileName = "TemplateLandmarks", order = 401)]
    public sealed class TemplateLandmarks : ScriptableObject
    {
        [Serializable]
        struct Entry
        {
            public string name;
            public int vertex;
        }

        [SerializeField] List<Entry> landmarks = new List<Entry>();

        public int Count => landmarks.Count;

        public LandmarkSet ToLandmarkSet()
        {
            var set = new LandmarkSet();
            foreach (var e in landmarks) set.Landmarks.Add(new Landmark(e.name, e.vertex));
            return set;
        }

        public void SetLandmarks(LandmarkSet set)
        {
            landmarks.Clear();
            foreach (var l in set.Landmarks) landmarks.Add(new Entry { name = l.Name, vertex = l.Vertex });
        }

        /// <summary>Reads a landmarks file (a bad one throws with file and line, and changes nothing).</summary>
        public void LoadJson(string json, string file) => SetLandmarks(LandmarkSet.Parse(json, file));
    }
}
