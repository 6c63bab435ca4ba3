using System;
using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Blendshape names → indices of a mesh, and weight clamping. Names match exactly first and
    /// then ignoring case, because expression names come from file stems ("Smile.obj") that
    /// users retype in their own scripts.
    /// </summary>
    public sealed class BlendShapeWeightMap
    {
        public const float MinWeight = 0f;
        public const float MaxWeight = 100f;

        readonly Dictionary<string, int> _exact = new Dictionary<string, int>(StringComparer.Ordinal);
        readonly Dictionary<string, int> _folded = new Dictionary<string, int>(StringComparer.OrdinalIgnoreCase);
        readonly List<string> _names = new List<string>();

        public BlendShapeWeightMap(Mesh mesh)
        {
            if (mesh == null) return;
            for (int i = 0; i < mesh.blendShapeCount; i++)
            {
                string n = mesh.GetBlendShapeName(i);
                _names.Add(n);
                if (!_exact.ContainsKey(n)) _exact.Add(n, i);
                if (!_folded.ContainsKey(n)) _folded.Add(n, i);
            }
        }

        public IReadOnlyList<string> Names => _names;

        /// <summary>The blendshape's index, or −1 when the mesh has none of that name.</summary>
        public int IndexOf(string name)
        {
            if (name == null) return -1;
            if (_exact.TryGetValue(name, out int i)) return i;
            return _folded.TryGetValue(name, out i) ? i : -1;
        }

        public static float Clamp(float weight) =>
            float.IsNaN(weight) ? MinWeight : Math.Max(MinWeight, Math.Min(MaxWeight, weight));
    }
}
