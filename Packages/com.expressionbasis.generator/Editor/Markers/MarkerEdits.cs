using System;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Changes to a <see cref="CorrespondenceMarkers"/> asset from the marker window,
    /// apart from the GUI so the rule "record Undo and set dirty only on a real change" is tested.</summary>
    public static class MarkerEdits
    {
        /// <summary>Sets the asset's source and target meshes. <paramref name="record"/> (Undo.RecordObject)
        /// is called once, before the change, and only when a value differs; returns whether
        /// anything changed (then the caller sets the asset dirty).</summary>
        public static bool SetMeshes(CorrespondenceMarkers markers, UnityEngine.Object source, UnityEngine.Object target,
                                     Action<CorrespondenceMarkers> record)
        {
            // A scene object as the target stands for its Mesh asset (refused before anything is
            // recorded when it has none), so a repaint with the same scene object changes nothing.
            target = CorrespondenceMarkers.AssetFor(target);
            // Unity's != (a destroyed object equals null), as the engine compares objects.
            bool sourceChanged = markers.SourceMesh != source;
            bool targetChanged = markers.TargetMesh != target;
            if (!sourceChanged && !targetChanged) return false;
            record(markers);
            if (sourceChanged) markers.SourceMesh = source;
            if (targetChanged) markers.TargetMesh = target;
            return true;
        }

        /// <summary>Moves pair <paramref name="index"/>'s target to vertex <paramref name="target"/>
        /// (a dot dragged in the Scene view), keeping its source, name and no confidence (a person
        /// placed it). <paramref name="record"/> is called once before a real change; returns whether anything changed.</summary>
        public static bool MoveTarget(CorrespondenceMarkers markers, int index, int target, Action<CorrespondenceMarkers> record)
        {
            if (index < 0 || index >= markers.Pairs.Count || target < 0) return false;
            var p = markers.Pairs[index];
            if (p.Target == target) return false;
            record(markers);
            markers.SetAt(index, new Correspondence.MarkerPair(p.Source, target, p.Name));
            return true;
        }
    }
}
