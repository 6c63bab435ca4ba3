using System.Collections.Generic;
using UnityEngine;

namespace ExpressionBasis.Unity
{
    /// <summary>
    /// Shows a generated expression basis on its SkinnedMeshRenderer: one 0–100 slider per
    /// blendshape, applied with SetBlendShapeWeight. Runs in edit mode too ([ExecuteAlways]) so
    /// sliders preview without entering play mode; several non-zero weights mix expressions
    /// linearly, as deformation transfer's basis intends.
    /// Each row drives the blendshape of its name (looked up by <see cref="BlendShapeWeightMap"/>),
    /// never the one at its position, so a list that was reordered or edited in the inspector
    /// still drives the right shapes. The list is [NonReorderable]; a row whose name matches no
    /// blendshape, a duplicate, or a missing blendshape makes the list be rebuilt from the mesh
    /// (weights kept by name), so renamed or deleted rows come back.
    /// </summary>
    [ExecuteAlways]
    [RequireComponent(typeof(SkinnedMeshRenderer))]
    public sealed class ExpressionBasisPlayer : MonoBehaviour
    {
        [SerializeField, NonReorderable] List<ExpressionWeight> expressions = new List<ExpressionWeight>();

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
            var e = EntryOf(_map.IndexOf(expression));
            if (e == null) return false;
            e.Weight = weight;
            _renderer.SetBlendShapeWeight(_map.IndexOf(e.Name), e.Weight);
            return true;
        }

        public float GetWeight(string expression)
        {
            EnsureMap();
            var e = EntryOf(_map.IndexOf(expression));
            return e != null ? e.Weight : 0f;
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
                var e = EntryOf(_map.IndexOf(kv.Key));
                if (e == null) unknown.Add(kv.Key);
                else e.Weight = kv.Value;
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

        /// <summary>The row that drives blendshape <paramref name="index"/>, or null.</summary>
        ExpressionWeight EntryOf(int index)
        {
            if (index < 0) return null;
            foreach (var e in expressions)
                if (e != null && _map.IndexOf(e.Name) == index) return e;
            return null;
        }

        void EnsureMap()
        {
            if (_renderer == null || _map == null || _renderer.sharedMesh != _mappedMesh || !ListMatchesMesh()) Refresh();
        }

        /// <summary>True when every blendshape has exactly one row, by name.</summary>
        bool ListMatchesMesh()
        {
            if (expressions.Count != _map.Names.Count) return false;
            var seen = new bool[_map.Names.Count];
            foreach (var e in expressions)
            {
                int i = e == null ? -1 : _map.IndexOf(e.Name);
                if (i < 0 || seen[i]) return false;
                seen[i] = true;
            }
            return true;
        }

        void Apply()
        {
            if (_renderer == null) return;
            if (_renderer.sharedMesh != _mappedMesh || _map == null || !ListMatchesMesh()) { Refresh(); return; }
            foreach (var e in expressions)
            {
                int i = _map.IndexOf(e.Name);
                if (_renderer.GetBlendShapeWeight(i) != e.Weight) _renderer.SetBlendShapeWeight(i, e.Weight);
            }
        }
    }
}
