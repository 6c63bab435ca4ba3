using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// The window's preview pane: source and target side by side, each showing the current
    /// weights (one expression or a mix), scaled to the same size, lit by the utility's two
    /// lights, with orbit (drag) and zoom (wheel).
    /// </summary>
    public sealed class ExpressionPreview
    {
        const float FieldOfView = 30f;
        PreviewRenderUtility _utility;
        readonly OrbitCamera _orbit = new OrbitCamera();
        Mesh _source, _target, _sourceShown, _targetShown;
        Material _material;

        public void SetMeshes(Mesh source, Mesh target)
        {
            Dispose();
            _source = source;
            _target = target;
            _sourceShown = CopyOf(source);
            _targetShown = CopyOf(target);
            _orbit.Frame(Vector3.zero, 2.2f, FieldOfView); // two unit spheres side by side
        }

        public bool HasMeshes => _target != null;

        public void Draw(Rect rect, IReadOnlyList<float> weights)
        {
            if (_target == null) return;
            HandleInput(rect);
            if (Event.current.type != EventType.Repaint) return;
            if (_utility == null)
            {
                _utility = new PreviewRenderUtility();
                _material = AssetDatabase.GetBuiltinExtraResource<Material>("Default-Material.mat");
            }
            if (_sourceShown != null) _sourceShown.SetVertices(BlendShapeMixer.Mix(_source, weights));
            _targetShown.SetVertices(BlendShapeMixer.Mix(_target, weights));
            if (_sourceShown != null) _sourceShown.RecalculateNormals();
            _targetShown.RecalculateNormals();

            _utility.BeginPreview(rect, new GUIStyle());
            var cam = _utility.camera;
            cam.transform.position = _orbit.Position;
            cam.transform.rotation = _orbit.Rotation;
            cam.nearClipPlane = 0.01f;
            cam.farClipPlane = 100f;
            if (_sourceShown != null) DrawNormalized(_sourceShown, -1.1f);
            DrawNormalized(_targetShown, _sourceShown != null ? 1.1f : 0f);
            _utility.Render();
            _utility.EndAndDrawPreview(rect);
        }

        void DrawNormalized(Mesh mesh, float x)
        {
            MeshBounds.Sphere(mesh.vertices, out var center, out float radius);
            float s = 1f / radius;
            var matrix = Matrix4x4.TRS(new Vector3(x, 0f, 0f) - s * center, Quaternion.identity, new Vector3(s, s, s));
            for (int i = 0; i < mesh.subMeshCount; i++) _utility.DrawMesh(mesh, matrix, _material, i);
        }

        void HandleInput(Rect rect)
        {
            var e = Event.current;
            if (!rect.Contains(e.mousePosition)) return;
            if (e.type == EventType.MouseDrag) { _orbit.Drag(e.delta); e.Use(); }
            else if (e.type == EventType.ScrollWheel) { _orbit.Zoom(e.delta.y); e.Use(); }
        }

        static Mesh CopyOf(Mesh m)
        {
            if (m == null) return null;
            var c = new Mesh { hideFlags = HideFlags.HideAndDontSave, indexFormat = m.indexFormat };
            c.SetVertices(m.vertices);
            c.subMeshCount = m.subMeshCount;
            for (int i = 0; i < m.subMeshCount; i++) c.SetTriangles(m.GetTriangles(i), i);
            c.RecalculateNormals();
            return c;
        }

        public void Dispose()
        {
            if (_utility != null) { _utility.Cleanup(); _utility = null; }
            if (_sourceShown != null) Object.DestroyImmediate(_sourceShown);
            if (_targetShown != null) Object.DestroyImmediate(_targetShown);
            _sourceShown = _targetShown = null;
        }
    }
}
