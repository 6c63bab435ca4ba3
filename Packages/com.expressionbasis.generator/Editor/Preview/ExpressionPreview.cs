using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// The window's preview pane: source and target side by side, each showing the current
    /// weights (one expression or a mix), scaled to the same size, lit by the utility's two
    /// lights and a grey ambient, with orbit (drag) and zoom (wheel). The framing (centre and
    /// scale of each mesh) is fitted once, from the neutral, so that an expression moves the face
    /// within a still frame instead of re-centring it on every slider change. The camera's field
    /// of view is the one the orbit distance was computed for (PreviewRenderUtility starts at 15°).
    /// Weights go to blendshapes by name (<see cref="BlendShapeMixer"/>): a Unity mesh target keeps
    /// its own shapes first, so the i-th expression is not the target's i-th blendshape.
    /// The preview owns the source mesh it is given (built for it alone) and destroys it with its
    /// copies; the target is the saved asset and is never destroyed.
    /// </summary>
    public sealed class ExpressionPreview
    {
        public const float FieldOfView = 30f;
        static readonly Color Ambient = new Color(0.25f, 0.25f, 0.25f);
        PreviewRenderUtility _utility;
        readonly OrbitCamera _orbit = new OrbitCamera();
        Mesh _source, _target, _sourceShown, _targetShown;
        Material _material;
        PreviewFraming _sourceFrame, _targetFrame;
        IReadOnlyList<string> _names = new string[0];

        /// <summary>Shows <paramref name="target"/> (and <paramref name="source"/>, null for none,
        /// whose ownership passes to the preview) for weights of the blendshapes <paramref name="names"/>.</summary>
        public void SetMeshes(Mesh source, Mesh target, IReadOnlyList<string> names)
        {
            Dispose();
            _source = source;
            _target = target;
            _names = names ?? new string[0];
            _sourceShown = CopyOf(source);
            _targetShown = CopyOf(target);
            bool sideBySide = source != null;
            _sourceFrame = sideBySide ? PreviewFraming.Fit(source.vertices, -1.1f) : null;
            _targetFrame = PreviewFraming.Fit(target.vertices, sideBySide ? 1.1f : 0f);
            _orbit.Frame(Vector3.zero, 2.2f, FieldOfView); // two unit spheres side by side
        }

        public bool HasMeshes => _target != null;

        /// <summary>The meshes drawn: copies of the source and target, posed by <see cref="Pose"/>.</summary>
        public Mesh SourceShown => _sourceShown;
        public Mesh TargetShown => _targetShown;

        /// <summary>Poses the drawn copies: <c>weights[i]</c> (0–100) for the blendshape named <c>names[i]</c>.</summary>
        public void Pose(IReadOnlyList<float> weights)
        {
            if (_target == null) return;
            if (_sourceShown != null)
            {
                _sourceShown.SetVertices(BlendShapeMixer.Mix(_source, _names, weights));
                _sourceShown.RecalculateNormals();
            }
            _targetShown.SetVertices(BlendShapeMixer.Mix(_target, _names, weights));
            _targetShown.RecalculateNormals();
        }

        public void Draw(Rect rect, IReadOnlyList<float> weights)
        {
            if (_target == null) return;
            HandleInput(rect);
            if (Event.current.type != EventType.Repaint) return;
            if (_utility == null)
            {
                _utility = new PreviewRenderUtility();
                _material = OutputWriter.DefaultMaterial();
                _utility.cameraFieldOfView = FieldOfView;
                _utility.ambientColor = Ambient;
            }
            Pose(weights);

            _utility.BeginPreview(rect, GUIStyle.none);
            Place(_utility, _orbit);
            if (_sourceShown != null) DrawFramed(_sourceShown, _sourceFrame);
            DrawFramed(_targetShown, _targetFrame);
            _utility.Render();
            _utility.EndAndDrawPreview(rect);
        }

        /// <summary>Puts the utility's camera where the orbit says, and its key light (the first;
        /// PreviewRenderUtility.cs leaves it at the identity rotation, shining along +z, while the
        /// orbit's camera starts looking along −z at the face) turned with the camera, so that it
        /// lights the side the camera sees, a little from above and to the side.</summary>
        public static void Place(PreviewRenderUtility utility, OrbitCamera orbit)
        {
            var cam = utility.camera;
            cam.transform.position = orbit.Position;
            cam.transform.rotation = orbit.Rotation;
            cam.nearClipPlane = 0.01f;
            cam.farClipPlane = 100f;
            var lights = utility.lights;
            if (lights.Length > 0 && lights[0] != null)
                lights[0].transform.rotation = Quaternion.Euler(orbit.Pitch + 20f, orbit.Yaw - 25f, 0f);
        }

        void DrawFramed(Mesh mesh, PreviewFraming frame)
        {
            var matrix = Matrix4x4.TRS(frame.Translation, Quaternion.identity, new Vector3(frame.Scale, frame.Scale, frame.Scale));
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

        /// <summary>Releases the render utility, the drawn copies and the source mesh (the target
        /// asset stays); <see cref="HasMeshes"/> is false after it.</summary>
        public void Dispose()
        {
            if (_utility != null) { _utility.Cleanup(); _utility = null; }
            if (_sourceShown != null) Object.DestroyImmediate(_sourceShown);
            if (_targetShown != null) Object.DestroyImmediate(_targetShown);
            if (_source != null && !ReferenceEquals(_source, _target)) Object.DestroyImmediate(_source);
            _sourceShown = _targetShown = _source = _target = null;
            _names = new string[0];
        }
    }
}
