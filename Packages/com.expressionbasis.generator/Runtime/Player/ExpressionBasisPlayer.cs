using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Shows a generated expression basis on its SkinnedMeshRenderer: one 0–100 slider per
    /// blendshape, applied with SetBlendShapeWeight. Runs in edit mode too ([ExecuteAlways]) so
    /// sliders preview without entering play mode; several non-zero weights mix expressions
    /// linearly, as deformation transfer's basis intends.
    /// </summary>
    [ExecuteAlways]
    [RequireComponent(typeof(SkinnedMeshRenderer))]
    public sealed class ExpressionBasisPlayer : MonoBehaviour
    {
        [SerializeField] List<ExpressionWeight> expressions = new List<ExpressionWeight>();

        SkinnedMeshRenderer _renderer;
        Mesh _mappedMesh;
        BlendShapeWeightMap _map;

        public IReadOnlyList<ExpressionWeight> Expressions => expressions;

        void OnEnable() => Refresh();

        // The inspector's sliders change the serialized list; push them to the renderer.
        void OnValidate() => Apply();

        void Update() => Apply();

        /// <summary>Lists the renderer's blendshapes, keeping the weights of names already listed.</summary>
        public void Refresh()
        {
            _renderer = GetComponent<SkinnedMeshRenderer>();
            var mesh = _renderer != null ? _renderer.sharedMesh : null;
            _map = new BlendShapeWeightMap(mesh);
            _mappedMesh = mesh;
            var old = new Dictionary<string, float>();
            foreach (var e in expressions) if (e != null && e.Name != null) old[e.Name] = e.Weight;
            expressions.Clear();
            foreach (var n in _map.Names)
                expressions.Add(new ExpressionWeight(n, old.TryGetValue(n, out float w) ? w : 0f));
            Apply();
        }

        /// <summary>Sets one expression's weight (clamped to 0–100); false when no blendshape has that name.</summary>
        public bool SetWeight(string expression, float weight)
        {
            EnsureMap();
            int i = _map.IndexOf(expression);
            if (i < 0 || i >= expressions.Count) return false;
            expressions[i].Weight = weight;
            _renderer.SetBlendShapeWeight(i, expressions[i].Weight);
            return true;
        }

        public float GetWeight(string expression)
        {
            EnsureMap();
            int i = _map.IndexOf(expression);
            return i >= 0 && i < expressions.Count ? expressions[i].Weight : 0f;
        }

        /// <summary>Shows a whole expression: the named weights, every other one at 0. Returns
        /// the names that matched no blendshape.</summary>
        public List<string> ApplyExpression(IDictionary<string, float> weights)
        {
            EnsureMap();
            foreach (var e in expressions) e.Weight = 0f;
            var unknown = new List<string>();
            foreach (var kv in weights)
            {
                int i = _map.IndexOf(kv.Key);
                if (i < 0 || i >= expressions.Count) unknown.Add(kv.Key);
                else expressions[i].Weight = kv.Value;
            }
            Apply();
            return unknown;
        }

        /// <summary>Back to the neutral: every weight 0.</summary>
        public void ResetWeights()
        {
            EnsureMap();
            foreach (var e in expressions) e.Weight = 0f;
            Apply();
        }

        void EnsureMap()
        {
            if (_renderer == null || _map == null || _renderer.sharedMesh != _mappedMesh) Refresh();
        }

        void Apply()
        {
            if (_renderer == null) return;
            if (_renderer.sharedMesh != _mappedMesh) { Refresh(); return; }
            for (int i = 0; i < expressions.Count; i++)
                if (_renderer.GetBlendShapeWeight(i) != expressions[i].Weight)
                    _renderer.SetBlendShapeWeight(i, expressions[i].Weight);
        }
    }
}
