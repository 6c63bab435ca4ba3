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
    /// A weight is sent to the renderer only when the player's own value for it changes (a slider,
    /// <see cref="SetWeight"/>), and once for all when the mesh is (re)listed: a weight that an
    /// Animator or another script sets is left alone until then. <see cref="ApplyExpression"/> and
    /// <see cref="ResetWeights"/> are explicit and set every weight.
    /// </summary>
    [ExecuteAlways]
    [RequireComponent(typeof(SkinnedMeshRenderer))]
    public sealed class ExpressionBasisPlayer : MonoBehaviour
    {
        [SerializeField, NonReorderable] List<ExpressionWeight> expressions = new List<ExpressionWeight>();

        SkinnedMeshRenderer _renderer;
        Mesh _mappedMesh;
        BlendShapeWeightMap _map;
        /// <summary>The weight last sent to the renderer, per blendshape index; NaN for never.</summary>
        float[] _applied = new float[0];
        /// <summary>Scratch for <see cref="ListMatchesMesh"/>, kept so that Update allocates nothing.</summary>
        bool[] _seen = new bool[0];

        public IReadOnlyList<ExpressionWeight> Expressions => expressions;

        void OnEnable() => Refresh();

        // The inspector's sliders change the serialized list; push what changed to the renderer.
        void OnValidate() => Apply(false);

        void Update() => Apply(false);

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
            // A shape not listed yet starts at the renderer's own weight (what the artist set), not 0.
            for (int i = 0; i < _map.Names.Count; i++)
            {
                string n = _map.Names[i];
                expressions.Add(new ExpressionWeight(n, old.TryGetValue(n, out float w) ? w : _renderer.GetBlendShapeWeight(i)));
            }
            _applied = new float[_map.Names.Count];
            for (int i = 0; i < _applied.Length; i++) _applied[i] = float.NaN;
            Apply(false);
        }

        /// <summary>Sets one expression's weight (clamped to 0–100); false when no blendshape has that name.</summary>
        public bool SetWeight(string expression, float weight)
        {
            EnsureMap();
            var e = EntryOf(_map.IndexOf(expression));
            if (e == null) return false;
            e.Weight = weight;
            Push(_map.IndexOf(e.Name), e.Weight);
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
            Apply(true);
            return unknown;
        }

        /// <summary>Back to the neutral: every weight 0.</summary>
        public void ResetWeights()
        {
            EnsureMap();
            foreach (var e in expressions) e.Weight = 0f;
            Apply(true);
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
            if (_seen.Length != _map.Names.Count) _seen = new bool[_map.Names.Count];
            var seen = _seen;
            System.Array.Clear(seen, 0, seen.Length);
            foreach (var e in expressions)
            {
                int i = e == null ? -1 : _map.IndexOf(e.Name);
                if (i < 0 || seen[i]) return false;
                seen[i] = true;
            }
            return true;
        }

        /// <summary>Sends the rows' weights to the renderer: every one when <paramref name="all"/>,
        /// else only those that changed since they were last sent.</summary>
        void Apply(bool all)
        {
            if (_renderer == null) return;
            if (_renderer.sharedMesh != _mappedMesh || _map == null || !ListMatchesMesh()) { Refresh(); return; }
            foreach (var e in expressions)
            {
                int i = _map.IndexOf(e.Name);
                if (all || !(_applied[i] == e.Weight)) Push(i, e.Weight);
            }
        }

        void Push(int index, float weight)
        {
            _renderer.SetBlendShapeWeight(index, weight);
            if (index < _applied.Length) _applied[index] = weight;
        }
    }
}
