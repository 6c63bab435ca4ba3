using System;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>One row of the player's inspector: a basis expression and its slider.</summary>
    [Serializable]
    public sealed class ExpressionWeight
    {
        [SerializeField] string name;
        [SerializeField, Range(0f, 100f)] float weight;

        public ExpressionWeight(string name, float weight) { this.name = name; this.weight = weight; }

        public string Name => name;
        public float Weight { get => weight; set => weight = BlendShapeWeightMap.Clamp(value); }
    }
}
