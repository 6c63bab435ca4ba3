using System.IO;
using ExpressionBasis.Correspondence;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Places correspondence markers in the Scene view: both meshes are shown side by side;
    /// click a vertex on the source, then one on the target, to add a pair. Pairs are numbered
    /// dots on both meshes; the list selects and deletes them. <b>Suggest markers</b> proposes a
    /// pair for each of the template's landmarks (<see cref="TemplateLandmarks"/>); their dots on the
    /// target are coloured by confidence (red low, green high), and any target dot can be dragged
    /// to another vertex. Every change goes through Undo.
    /// </summary>
    public sealed class MarkerPlacementWindow : EditorWindow
    {
        [SerializeField] CorrespondenceMarkers markers;
        [SerializeField] TemplateLandmarks landmarks;
        int _dragging = -1;
        int _dragGroup;
        MarkerMeshView _source, _target;
        int _pendingSource = -1;
        int _selected = -1;
        Vector2 _scroll;
        string _message;

        [MenuItem("Window/Expression Basis Markers")]
        public static void Open() => GetWindow<MarkerPlacementWindow>("Expression Basis Markers");

        void OnEnable() => SceneView.duringSceneGui += OnSceneGUI;

        void OnDisable()
        {
            SceneView.duringSceneGui -= OnSceneGUI;
            HideMeshes();
        }

        void OnGUI()
        {
            markers = (CorrespondenceMarkers)EditorGUILayout.ObjectField("Markers", markers, typeof(CorrespondenceMarkers), false);
            if (markers == null) { EditorGUILayout.HelpBox("Create one with Assets → Create → Expression Basis → Correspondence Markers.", MessageType.Info); return; }
            var sourceMesh = EditorGUILayout.ObjectField("Source mesh", markers.SourceMesh, typeof(Object), false);
            var targetMesh = EditorGUILayout.ObjectField("Target mesh", markers.TargetMesh, typeof(Object), true);
            // Only a real change is recorded: OnGUI runs on every event, and an Undo step (or a
            // dirty asset) per repaint would be noise.
            // A scene object as the target is stored as the Mesh asset it shows (an asset cannot
            // keep a scene reference); one without a Mesh asset is refused with the reason.
            try
            {
                if (MarkerEdits.SetMeshes(markers, sourceMesh, targetMesh, m => Undo.RecordObject(m, "Set Marker Meshes")))
                    EditorUtility.SetDirty(markers);
            }
            catch (System.ArgumentException e) { _message = e.Message; }
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button(_source == null ? "Show meshes in Scene view" : "Hide meshes")) { if (_source == null) ShowMeshes(); else HideMeshes(); }
            if (GUILayout.Button("Import JSON…")) Import();
            if (GUILayout.Button("Export JSON…")) Export();
            EditorGUILayout.EndHorizontal();
            landmarks = (TemplateLandmarks)EditorGUILayout.ObjectField("Template landmarks", landmarks, typeof(TemplateLandmarks), false);
            EditorGUILayout.BeginHorizontal();
            EditorGUI.BeginDisabledGroup(landmarks == null);
            if (GUILayout.Button("Import landmarks JSON…")) ImportLandmarks();
            EditorGUI.EndDisabledGroup();
            EditorGUI.BeginDisabledGroup(landmarks == null || _source == null || _target == null);
            if (GUILayout.Button("Suggest markers")) Suggest();
            EditorGUI.EndDisabledGroup();
            EditorGUILayout.EndHorizontal();
            EditorGUILayout.LabelField(_pendingSource < 0 ? "Click a source vertex." : $"Source vertex {_pendingSource} chosen: click the target vertex.");
            if (_message != null) EditorGUILayout.HelpBox(_message, MessageType.Error);
            if (_source != null && _target != null)
            {
                foreach (var p in markers.Validate(_source.Layout.PositionCount, _target.Layout.PositionCount))
                    EditorGUILayout.HelpBox(p, MessageType.Warning);
                string other = markers.Pairs.Count > 0 && markers.MadeFor != null
                    ? markers.MadeFor.Mismatch(_source.Path, _source.Fingerprint, _target.Path, _target.Fingerprint) : null;
                if (other != null) EditorGUILayout.HelpBox("These markers: " + other, MessageType.Warning);
            }

            _scroll = EditorGUILayout.BeginScrollView(_scroll);
            for (int i = 0; i < markers.Pairs.Count; i++)
            {
                EditorGUILayout.BeginHorizontal();
                EditorGUILayout.LabelField((i == _selected ? "▶ " : "") + $"{i + 1}. {Describe(markers.Pairs[i])}");
                if (GUILayout.Button("Select", GUILayout.Width(60f))) { _selected = i; SceneView.RepaintAll(); }
                if (GUILayout.Button("✕", GUILayout.Width(24f)))
                {
                    Undo.RecordObject(markers, "Delete Marker");
                    markers.RemoveAt(i);
                    EditorUtility.SetDirty(markers);
                    _selected = -1;
                }
                EditorGUILayout.EndHorizontal();
            }
            EditorGUILayout.EndScrollView();
        }

        void ShowMeshes()
        {
            _message = null;
            HideMeshes();
            try
            {
                _source = MarkerMeshView.Create(markers.SourceMesh, "Markers: source", -1f);
                _target = MarkerMeshView.Create(markers.TargetMesh, "Markers: target", +1f);
                if (_source == null || _target == null) { _message = "Set both the source and the target mesh (OBJ assets or meshes)."; HideMeshes(); }
            }
            catch (System.Exception e) { _message = ErrorText.Describe(e); HideMeshes(); }
            SceneView.RepaintAll();
        }

        void HideMeshes()
        {
            _source?.Destroy();
            _target?.Destroy();
            _source = _target = null;
            _pendingSource = -1;
        }

        void OnSceneGUI(SceneView view)
        {
            if (markers == null || _source == null || _target == null) return;
            var e = Event.current;
            int control = GUIUtility.GetControlID(FocusType.Passive);
            if (e.type == EventType.Layout) HandleUtility.AddDefaultControl(control);
            if (e.type == EventType.MouseDown && e.button == 0 && !e.alt)
            {
                var ray = HandleUtility.GUIPointToWorldRay(e.mousePosition);
                _dragging = TargetDotUnder(ray);
                if (_dragging >= 0) { Undo.IncrementCurrentGroup(); _dragGroup = Undo.GetCurrentGroup(); _selected = _dragging; }
                else Click(ray);
                e.Use();
            }
            else if (e.type == EventType.MouseDrag && _dragging >= 0)
            {
                int t = _target.Pick(HandleUtility.GUIPointToWorldRay(e.mousePosition), out _);
                if (MarkerEdits.MoveTarget(markers, _dragging, t, m => Undo.RecordObject(m, "Move Marker"))) EditorUtility.SetDirty(markers);
                e.Use();
            }
            else if (e.type == EventType.MouseUp && _dragging >= 0)
            {
                Undo.CollapseUndoOperations(_dragGroup); // one drag, one Undo step
                _dragging = -1;
                e.Use();
            }
            if (e.type == EventType.Repaint) DrawPairs(view);
        }

        void Click(Ray ray)
        {
            int s = _source.Pick(ray, out float ds);
            int t = _target.Pick(ray, out float dt);
            if (s >= 0 && (t < 0 || ds <= dt)) { _pendingSource = s; }
            else if (t >= 0 && _pendingSource >= 0)
            {
                Undo.RecordObject(markers, "Add Marker");
                markers.Add(new MarkerPair(_pendingSource, t));
                // The indices are the shown meshes': record which meshes (path and layout), so
                // that Generate refuses the markers for any other mesh or vertex order.
                markers.RecordMeshes(_source.Path, _source.Fingerprint, _target.Path, _target.Fingerprint);
                EditorUtility.SetDirty(markers);
                _pendingSource = -1;
            }
            Repaint();
        }

        void DrawPairs(SceneView view)
        {
            var normal = view.camera != null ? -view.camera.transform.forward : Vector3.forward;
            for (int i = 0; i < markers.Pairs.Count; i++)
            {
                var pair = markers.Pairs[i];
                Handles.color = i == _selected ? Color.yellow : Color.cyan;
                Dot(_source.PositionOf(pair.Source), normal, i + 1);
                if (i != _selected && pair.Confidence.HasValue) Handles.color = ConfidenceColour(pair.Confidence.Value);
                Dot(_target.PositionOf(pair.Target), normal, i + 1);
            }
            if (_pendingSource >= 0) { Handles.color = Color.yellow; Dot(_source.PositionOf(_pendingSource), normal, markers.Pairs.Count + 1); }
        }

        /// <summary>Red (0) through yellow (0.5) to green (1), as the command line's preview.</summary>
        public static Color ConfidenceColour(double confidence)
        {
            float t = (float)System.Math.Max(0, System.Math.Min(1, confidence));
            return t < 0.5f ? new Color(0.94f, 0.24f + 1.4f * t, 0.2f) : new Color(0.94f - 1.6f * (t - 0.5f), 0.94f, 0.24f);
        }

        /// <summary>The pair whose target dot the ray picks (its vertex, or one within a dot's size), or −1.</summary>
        int TargetDotUnder(Ray ray)
        {
            int t = _target.Pick(ray, out _);
            var at = _target.PositionOf(t);
            if (at == null) return -1;
            int best = -1;
            float bestDistance = 0.03f * _target.Radius;
            for (int i = 0; i < markers.Pairs.Count; i++)
            {
                var p = _target.PositionOf(markers.Pairs[i].Target);
                if (p == null) continue;
                float d = (p.Value - at.Value).magnitude;
                if (d <= bestDistance) { bestDistance = d; best = i; }
            }
            return best;
        }

        void Suggest()
        {
            try
            {
                var result = MarkerSuggest.Fill(markers, landmarks, _source.Layout, _target.Layout, m => Undo.RecordObject(m, "Suggest Markers"));
                markers.RecordMeshes(_source.Path, _source.Fingerprint, _target.Path, _target.Fingerprint);
                EditorUtility.SetDirty(markers);
                _message = result.Pose.Ambiguous
                    ? "The pose is ambiguous: check the suggestion, or click a few pairs first. " + Pipeline.SuggestMarkersCommand.PoseLine(result.Pose)
                    : null;
                _selected = -1;
            }
            catch (System.Exception e) { _message = ErrorText.Describe(e); }
            SceneView.RepaintAll();
        }

        void ImportLandmarks()
        {
            string path = EditorUtility.OpenFilePanel("Import template landmarks", "", "json");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                var json = File.ReadAllText(path);
                var set = ExpressionBasis.Landmarks.LandmarkSet.Parse(json, path); // read first so a bad file changes nothing
                Undo.RecordObject(landmarks, "Import Landmarks");
                landmarks.SetLandmarks(set);
                EditorUtility.SetDirty(landmarks);
                _message = null;
            }
            catch (System.Exception e) { _message = ErrorText.Describe(e); }
        }

        static void Dot(Vector3? at, Vector3 normal, int number)
        {
            if (at == null) return;
            Handles.DrawSolidDisc(at.Value, normal, 0.04f * HandleUtility.GetHandleSize(at.Value));
            Handles.Label(at.Value, number.ToString());
        }

        void Import()
        {
            string path = EditorUtility.OpenFilePanel("Import correspondence markers", "", "json");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                var set = MarkerSet.Read(path); // read first so a bad file changes nothing, not even Undo
                Undo.RecordObject(markers, "Import Markers");
                markers.SetPairs(set);
                EditorUtility.SetDirty(markers);
                _message = null;
            }
            catch (System.Exception e) { _message = ErrorText.Describe(e); }
        }

        static string Describe(MarkerPair p) =>
            p.Name == null ? $"{p.Source} → {p.Target}" : $"{p.Source} → {p.Target} ({p.Name})";

        void Export()
        {
            string path = EditorUtility.SaveFilePanel("Export correspondence markers", "", markers.name + ".json", "json");
            if (string.IsNullOrEmpty(path)) return;
            ExpressionBasis.IO.AtomicFile.WriteAllText(path, markers.ToJson());
        }
    }
}
