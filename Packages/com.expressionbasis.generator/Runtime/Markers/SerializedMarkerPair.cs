using System;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>One correspondence marker: a source vertex and the target vertex it matches
    /// (OBJ position indices, 0-based), optionally named ("left mouth corner").</summary>
    [Serializable]
    public sealed class MarkerPair : IEquatable<MarkerPair>
    {
        [SerializeField] int source;
        [SerializeField] int target;
        [SerializeField] string name;

        public MarkerPair() { }

        public MarkerPair(int source, int target, string name = null)
        {
            this.source = source;
            this.target = target;
            this.name = string.IsNullOrEmpty(name) ? null : name;
        }

        public int Source => source;
        public int Target => target;
        /// <summary>Null when unnamed (Unity serializes null strings as empty ones).</summary>
        public string Name => string.IsNullOrEmpty(name) ? null : name;

        public bool Equals(MarkerPair other) =>
            other != null && other.source == source && other.target == target && other.Name == Name;
        public override bool Equals(object obj) => Equals(obj as MarkerPair);
        public override int GetHashCode() => (source * 397) ^ target;
        public override string ToString() => Name == null ? $"{source} → {target}" : $"{source} → {target} ({Name})";
    }
}
