using System;
using ExpressionBasis.Correspondence;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// How a <see cref="CorrespondenceMarkers"/> asset stores one marker: the core's
    /// <see cref="MarkerPair"/> (a readonly struct Unity cannot serialize) as plain serialized
    /// fields. Everything else — validation, the JSON file — is the core's.
    /// </summary>
    [Serializable]
    public struct SerializedMarkerPair
    {
        [SerializeField] int source;
        [SerializeField] int target;
        [SerializeField] string name;
        // A suggested marker's confidence (suggest-markers); hasConfidence false for one placed by
        // hand and for assets saved before it existed (Unity reads a missing field as 0/false).
        [SerializeField] bool hasConfidence;
        [SerializeField] double confidence;

        public SerializedMarkerPair(MarkerPair pair)
        {
            source = pair.Source;
            target = pair.Target;
            name = pair.Name;
            hasConfidence = pair.Confidence.HasValue;
            confidence = pair.Confidence ?? 0;
        }

        /// <summary>The core's pair; Unity stores a missing name as "", which reads back as none.</summary>
        public MarkerPair ToCore() => new MarkerPair(source, target, string.IsNullOrEmpty(name) ? null : name, hasConfidence ? confidence : (double?)null);

        public static implicit operator MarkerPair(SerializedMarkerPair p) => p.ToCore();
        public static implicit operator SerializedMarkerPair(MarkerPair p) => new SerializedMarkerPair(p);
    }
}
