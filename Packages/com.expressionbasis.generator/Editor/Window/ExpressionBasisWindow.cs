using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Solve;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// Window → Expression Basis Generator. OBJ assets are read from their files with the
    /// package's reader (so vertex order is the file's, not the importer's); the transfer runs on
    /// a worker thread behind a cancelable progress bar; errors stay in the window.
    /// </summary>
    public sealed class ExpressionBasisWindow : EditorWindow
    {
        [SerializeField] Object sourceNeutral;
        [SerializeField] List<ShapeEntry> shapes = new List<ShapeEntry>();
        [SerializeField] Object targetNeutral;
        [SerializeField] CorrespondenceMarkers markers;
        [SerializeField] bool pin = true;
        [SerializeField] bool closure = true;
        [SerializeField] float pinTolerance = 1e-6f;
        [SerializeField] bool align = true;
        [SerializeField] bool locality = true;
        [SerializeField] bool acceptMarkers;
        [SerializeField] bool requireAllPieces;
        [SerializeField] bool followUnmatched;
        [SerializeField] bool writeObjs;
        [SerializeField] bool createPrefab = true;
        [SerializeField] bool addToScene = true;
        [SerializeField] bool assignToTarget = true;
        [SerializeField] string outputFolder = "Assets/ExpressionBasis";
        /// <summary>Which SkinnedMeshRenderer below a character's root is the face (when there are several).</summary>
        [SerializeField] int targetRendererIndex;

        readonly List<string> _errors = new List<string>();
        /// <summary>The last Generate's warnings (the job's: loose or mistaken markers, …).</summary>
        readonly List<string> _warnings = new List<string>();
        /// <summary>Whether the last Generate computed or reused the correspondence; an export's result.</summary>
        string _info;
        readonly VertexCountCache _counts = new VertexCountCache();
        readonly ExpressionPreview _preview = new ExpressionPreview();
        readonly List<float> _previewWeights = new List<float>();
        List<string> _resultNames = new List<string>();
        /// <summary>The expressions the preview shows (those of the last Generate that succeeded).</summary>
        List<string> _previewNames = new List<string>();
        WindowRun _run;
        Mesh _targetMesh;
        SkinnedMeshRenderer _targetRenderer;
        Material[] _targetMaterials;
        GenerateSettings _running;
        OutputPlan _plan;
        Vector2 _scroll;

        [MenuItem("Window/Expression Basis Generator")]
        public static void Open() => GetWindow<ExpressionBasisWindow>("Expression Basis Generator");

        void OnDisable()
        {
            // Closing (or a reload despite the lock): stop the worker and let reloads happen again.
            _run?.Abandon();
            _run = null;
            EditorApplication.update -= Poll;
            _preview.Dispose();
        }

        void OnGUI()
        {
            _scroll = EditorGUILayout.BeginScrollView(_scroll);
            EditorGUI.BeginDisabledGroup(_run != null);
            sourceNeutral = EditorGUILayout.ObjectField("Source neutral (OBJ)", sourceNeutral, typeof(Object), false);
            DrawShapeList();
            targetNeutral = EditorGUILayout.ObjectField("Target neutral", targetNeutral, typeof(Object), true);
            var below = TargetResolver.RenderersBelow(targetNeutral);
            if (below.Length > 1 && ReferenceEquals(TargetResolver.Pick(targetNeutral, 0), below[0]))
                targetRendererIndex = EditorGUILayout.Popup("Face renderer", targetRendererIndex, below.Select(r => r.name).ToArray());
            EditorGUILayout.BeginHorizontal();
            markers = (CorrespondenceMarkers)EditorGUILayout.ObjectField("Correspondence markers", markers, typeof(CorrespondenceMarkers), false);
            bool exportMap = false;
            EditorGUI.BeginDisabledGroup(markers == null);
            if (GUILayout.Button("Export correspondence map…", GUILayout.Width(190f))) exportMap = true;
            EditorGUI.EndDisabledGroup();
            EditorGUILayout.EndHorizontal();
            EditorGUI.BeginDisabledGroup(markers == null);
            // Markers whose residual after their similarity alignment is above 10% of the target's
            // diagonal are refused (above 4%: a warning); ticked, they are used anyway (--accept-markers).
            acceptMarkers = EditorGUILayout.Toggle("Accept markers with a large residual", acceptMarkers);
            EditorGUI.EndDisabledGroup();
            pin = EditorGUILayout.Toggle("Pin still vertices", pin);
            EditorGUI.BeginDisabledGroup(!pin);
            pinTolerance = EditorGUILayout.FloatField("Pin tolerance (× diagonal)", pinTolerance);
            EditorGUI.EndDisabledGroup();
            align = EditorGUILayout.Toggle("Align source to target", align);
            // Off: source pieces (teeth, eyeballs, lashes) that no marker touches are left out of the transfer.
            requireAllPieces = EditorGUILayout.Toggle("Require a marker on every source piece", requireAllPieces);
            // The target's own teeth, eyeballs, lashes or hair cards: at the neutral, or moved rigidly with the face.
            followUnmatched = EditorGUILayout.Toggle("Unmarked target pieces follow the face", followUnmatched);
            // Off: --no-locality. On, a vertex whose template region is still stays still.
            locality = EditorGUILayout.Toggle("Move only where the template moves", locality);
            closure = EditorGUILayout.Toggle("Close what the source closes (lids, lips)", closure);
            outputFolder = EditorGUILayout.TextField("Output folder", outputFolder);
            writeObjs = EditorGUILayout.Toggle("Also write one OBJ per expression", writeObjs);
            // "Assign" only for a renderer in a scene: changes to an imported model are not kept.
            bool skinned = TargetResolver.AssignableRendererOf(Target) != null && !ShapeList.IsObj(AssetDatabase.GetAssetPath(Target));
            if (skinned)
                assignToTarget = EditorGUILayout.Toggle("Assign to the target's SkinnedMeshRenderer", assignToTarget);
            EditorGUI.BeginDisabledGroup(skinned && assignToTarget);
            createPrefab = EditorGUILayout.Toggle("Create prefab", createPrefab);
            addToScene = EditorGUILayout.Toggle("Add to scene", addToScene);
            EditorGUI.EndDisabledGroup();

            var settings = Settings();
            var problems = GenerateSettingsValidation.Problems(settings);
            foreach (var p in problems) EditorGUILayout.HelpBox(p, MessageType.Warning);
            // A file that does not parse is shown with its file and line before Generate is tried.
            foreach (var path in new[] { settings.SourceNeutralPath, settings.TargetObjPath })
                if (_counts.ErrorOf(path) != null) EditorGUILayout.HelpBox(_counts.ErrorOf(path), MessageType.Error);
            EditorGUI.BeginDisabledGroup(problems.Count > 0);
            if (GUILayout.Button("Generate")) Generate(settings);
            EditorGUI.EndDisabledGroup();
            EditorGUI.EndDisabledGroup();

            if (_info != null) EditorGUILayout.HelpBox(_info, MessageType.Info);
            foreach (var w in _warnings) EditorGUILayout.HelpBox(w, MessageType.Warning);
            foreach (var e in _errors) EditorGUILayout.HelpBox(e, MessageType.Error);
            DrawPreview();
            EditorGUILayout.EndScrollView();
            // The save dialog is modal: opened once every layout group is closed.
            if (exportMap) ExportMap(settings);
        }

        void DrawShapeList()
        {
            EditorGUILayout.LabelField($"Source expressions ({shapes.Count}) — drag OBJ assets here");
            var drop = GUILayoutUtility.GetRect(0f, 100000f, 36f, 36f);
            HandleDrop(drop);
            var list = new ShapeList(shapes);
            for (int i = 0; i < list.Count; i++)
            {
                EditorGUILayout.BeginHorizontal();
                EditorGUILayout.LabelField($"{i + 1}. {list.Entries[i].Name}   ({list.Entries[i].AssetPath})");
                if (GUILayout.Button("↑", GUILayout.Width(24f))) list.Move(i, -1);
                if (GUILayout.Button("↓", GUILayout.Width(24f))) list.Move(i, +1);
                if (GUILayout.Button("✕", GUILayout.Width(24f))) list.RemoveAt(i);
                EditorGUILayout.EndHorizontal();
            }
        }

        void HandleDrop(Rect area)
        {
            var e = Event.current;
            if ((e.type != EventType.DragUpdated && e.type != EventType.DragPerform) || !area.Contains(e.mousePosition)) return;
            var paths = DragAndDrop.paths.Where(ShapeList.IsObj).ToList();
            DragAndDrop.visualMode = paths.Count > 0 ? DragAndDropVisualMode.Copy : DragAndDropVisualMode.Rejected;
            if (e.type == EventType.DragPerform && paths.Count > 0)
            {
                DragAndDrop.AcceptDrag();
                var exclude = new HashSet<string> { AssetDatabase.GetAssetPath(sourceNeutral), AssetDatabase.GetAssetPath(targetNeutral) };
                new ShapeList(shapes).AddPaths(paths, exclude);
            }
            e.Use();
        }

        /// <summary>The target Generate uses: the field's object, or the face's renderer below a character's root.</summary>
        Object Target => TargetResolver.Pick(targetNeutral, targetRendererIndex);

        GenerateSettings Settings()
        {
            string sourcePath = sourceNeutral != null ? AssetDatabase.GetAssetPath(sourceNeutral) : null;
            var target = Target;
            string targetPath = target != null ? AssetDatabase.GetAssetPath(target) : null;
            var targetMesh = ShapeList.IsObj(targetPath) ? null : TargetResolver.MeshOf(target);
            var s = new GenerateSettings
            {
                SourceNeutralPath = sourcePath,
                Shapes = shapes,
                TargetObjPath = ShapeList.IsObj(targetPath) ? targetPath : null,
                TargetIsMesh = targetMesh != null,
                TargetName = target != null ? target.name : null,
                HasMarkers = markers != null,
                OutputFolder = outputFolder,
                Pin = pin,
                PinTolerance = pinTolerance,
                Align = align,
                Locality = locality,
                Closure = closure,
                AcceptMarkers = acceptMarkers,
                RequireAllPieces = requireAllPieces,
                UnmatchedPieces = followUnmatched ? UnmatchedPieceMotion.Follow : UnmatchedPieceMotion.Stay,
                WriteObjs = writeObjs,
                CreatePrefab = createPrefab,
                AddToScene = addToScene,
                TargetIsSkinned = targetMesh != null && TargetResolver.AssignableRendererOf(target) != null,
                InPlayMode = EditorApplication.isPlayingOrWillChangePlaymode,
                TargetShapeNames = ShapeNamesOf(targetMesh),
                SourceVertexCount = _counts.Count(sourcePath),
                TargetVertexCount = targetMesh != null ? _counts.Count(targetMesh) : _counts.Count(s_TargetOrNull(targetPath)),
            };
            s.AssignToTarget = s.TargetIsSkinned && assignToTarget;
            if (markers != null && s.SourceVertexCount >= 0 && s.TargetVertexCount >= 0)
                s.MarkerProblems = markers.Validate(s.SourceVertexCount, s.TargetVertexCount);
            return s;
        }

        static List<string> ShapeNamesOf(Mesh mesh)
        {
            var names = new List<string>();
            if (mesh != null) for (int i = 0; i < mesh.blendShapeCount; i++) names.Add(mesh.GetBlendShapeName(i));
            return names;
        }

        static string MarkersName(CorrespondenceMarkers m)
        {
            string path = AssetDatabase.GetAssetPath(m);
            return string.IsNullOrEmpty(path) ? m.name : path;
        }

        static string s_TargetOrNull(string path) => ShapeList.IsObj(path) ? path : null;

        /// <summary>The request for these settings; <paramref name="targetMesh"/> is the Unity mesh
        /// target (null for an OBJ), welded here because Unity meshes are read on the main thread only.</summary>
        TransferRequest Request(GenerateSettings s, List<string> names, OutputPlan plan, Mesh targetMesh) =>
            new TransferRequest
            {
                SourceNeutralFile = Path.GetFullPath(s.SourceNeutralPath),
                ShapeFiles = shapes.Select(e => Path.GetFullPath(e.AssetPath)).ToList(),
                ShapeNames = names,
                TargetObjFile = s.TargetObjPath != null ? Path.GetFullPath(s.TargetObjPath) : null,
                // Unity meshes may only be read on the main thread: weld here, solve there.
                TargetMesh = targetMesh != null ? MeshWelder.Weld(targetMesh) : null,
                TargetName = s.TargetName,
                // A copy: the asset may change (or Undo) while the worker thread runs.
                Markers = markers != null ? markers.ToMarkerSet() : null,
                MarkersName = markers != null ? MarkersName(markers) : null,
                MarkersMadeFor = markers != null ? markers.MadeFor : null,
                // Made through the AssetDatabase on this thread before the worker writes OBJs into it.
                OutputFolder = plan != null ? s.OutputFolder : null,
                AcceptMarkers = s.AcceptMarkers,
                Transfer = new TransferOptions { Pin = s.Pin, PinTolerance = s.PinTolerance, Align = s.Align, UnmatchedPieces = s.UnmatchedPieces, Locality = s.Locality,
                                                 Closure = s.Closure ? new ClosureOptions() : null },
                RequireAllPieces = s.RequireAllPieces,
                ObjOutputFiles = plan != null ? plan.ObjPaths.Select(Path.GetFullPath).ToList() : new List<string>(),
                // Library/ExpressionBasis/Maps: the correspondence is computed once per meshes and markers.
                CorrespondenceCache = CorrespondenceCache.ForProject(),
            };

        void Generate(GenerateSettings s)
        {
            _errors.Clear();
            _warnings.Clear();
            _info = null;
            var names = shapes.Select(e => e.Name).ToList();
            var plan = OutputPlan.For(s, names);
            string replace = plan.ReplaceMessage(p => AssetDatabase.LoadAssetAtPath<Object>(p) != null || File.Exists(p));
            if (replace != null && !EditorUtility.DisplayDialog("Replace existing assets?", replace, "Replace", "Cancel"))
                return;
            // The Unity objects the results go to, held for the main thread after the solve.
            var target = Target;
            _targetMesh = s.TargetObjPath == null ? TargetResolver.MeshOf(target) : null;
            // Assigned to, or (assign off) the rig whose bones skin the new object.
            _targetRenderer = _targetMesh != null ? TargetResolver.SkinnedRendererOf(target) : null;
            _targetMaterials = _targetMesh != null ? TargetResolver.MaterialsOf(target) : null;
            var request = Request(s, names, plan, _targetMesh);
            _running = s;
            _plan = plan;
            _resultNames = names;
            // Assembly reloads wait until the run is collected (WindowRun releases them once, always).
            _run = WindowRun.Start(request);
            EditorApplication.update += Poll;
        }

        void Poll()
        {
            if (_run == null) { EditorApplication.update -= Poll; return; }
            if (!_run.IsCompleted)
            {
                if (EditorUtility.DisplayCancelableProgressBar("Expression Basis Generator", _run.Runner.Phase, _run.Runner.Fraction))
                    _run.Cancel();
                return;
            }
            EditorUtility.ClearProgressBar();
            EditorApplication.update -= Poll;
            var run = _run;
            _run = null;
            try
            {
                var outcome = run.Finish();
                _info = outcome.Job.Pieces == null ? outcome.CorrespondenceNote
                    : outcome.CorrespondenceNote + "\n" + outcome.Job.Pieces.SourceLine() + "\n" + outcome.Job.Pieces.TargetLine(_running.UnmatchedPieces);
                _warnings.AddRange(outcome.Job.Warnings);
                var mesh = OutputWriter.BuildMesh(outcome, _resultNames, (_running.TargetName ?? "Target") + " Expression Basis", _targetMesh);
                // A regeneration updates the existing asset in place; the preview shows the asset.
                OutputWriter.Save(mesh, _running, _plan, out var saved, _targetRenderer, _targetMaterials);
                _previewNames = _resultNames;
                _preview.SetMeshes(OutputWriter.BuildSourceMesh(outcome, _previewNames), saved, _previewNames);
                _previewWeights.Clear();
                _previewWeights.AddRange(_previewNames.Select(_ => 0f));
                if (_previewWeights.Count > 0) _previewWeights[0] = 100f;
            }
            catch (Exception e)
            {
                _errors.Add(ErrorText.Describe(e));
            }
            Repaint();
        }

        /// <summary>Export correspondence map…: the cached map of the current meshes and markers
        /// (computed by Generate) written where the user says, for <c>expression-basis generate --map</c>.</summary>
        void ExportMap(GenerateSettings s)
        {
            _errors.Clear();
            _warnings.Clear();
            _info = null;
            if (s.SourceNeutralPath == null || (s.TargetObjPath == null && !s.TargetIsMesh))
            {
                _errors.Add("Export correspondence map: set the source neutral and the target first.");
                return;
            }
            string path = EditorUtility.SaveFilePanel("Export correspondence map", "", (s.TargetName ?? "target") + "_map.json", "json");
            if (string.IsNullOrEmpty(path)) return;
            try
            {
                var targetMesh = s.TargetObjPath == null ? TargetResolver.MeshOf(Target) : null;
                TransferRunner.ExportMap(Request(s, new List<string>(), null, targetMesh), path);
                _info = $"Correspondence map exported to {path} (use it with expression-basis generate --map).";
            }
            catch (Exception e)
            {
                _errors.Add("Export correspondence map: " + ErrorText.Describe(e));
            }
        }

        void DrawPreview()
        {
            if (!_preview.HasMeshes) return;
            EditorGUILayout.LabelField("Preview (source | target) — drag to orbit, wheel to zoom");
            for (int i = 0; i < _previewWeights.Count && i < _previewNames.Count; i++)
                _previewWeights[i] = EditorGUILayout.Slider(_previewNames[i], _previewWeights[i], 0f, 100f);
            if (GUILayout.Button("Reset weights")) for (int i = 0; i < _previewWeights.Count; i++) _previewWeights[i] = 0f;
            var rect = GUILayoutUtility.GetRect(200f, 100000f, 320f, 320f);
            _preview.Draw(rect, _previewWeights);
        }
    }
}
