using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Landmarks;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// The marker tool's <b>Suggest markers</b>, apart from the GUI: the shown meshes in the
    /// markers' index space (OBJ positions), the core's suggestion (<see cref="MarkerSuggestion"/>),
    /// and the asset filled with it through one recorded change. A changed pair changes the
    /// markers' JSON and so the correspondence cache's key: the cached correspondence is not reused.
    /// </summary>
    public static class MarkerSuggest
    {
        /// <summary>A shown mesh as the core sees it: one point per OBJ position, triangles over positions.</summary>
        public static (Vec3[] positions, int[] triangles) CoreMesh(UnityMeshLayout layout)
        {
            var positions = new Vec3[layout.PositionCount];
            var seen = new bool[layout.PositionCount];
            for (int v = 0; v < layout.VertexCount; v++)
            {
                int p = layout.VertexToPosition[v];
                if (seen[p]) continue;
                seen[p] = true;
                var u = layout.Vertices[v];
                positions[p] = new Vec3(u.x, u.y, u.z);
            }
            var triangles = new List<int>();
            foreach (var sub in layout.SubMeshes)
                foreach (int v in sub) triangles.Add(layout.VertexToPosition[v]);
            return (positions, triangles.ToArray());
        }

        /// <summary>Suggests every landmark on the target and puts the pairs into <paramref name="markers"/>
        /// (<paramref name="record"/>, Undo.RecordObject, first). Returns the suggestion (pose, confidences).</summary>
        public static SuggestionResult Fill(CorrespondenceMarkers markers, TemplateLandmarks landmarks, UnityMeshLayout source, UnityMeshLayout target,
                                            Action<CorrespondenceMarkers> record)
        {
            if (landmarks == null || landmarks.Count == 0) throw new ArgumentException("Set the template's landmarks (a Template Landmarks asset imported from a landmarks file).");
            var set = landmarks.ToLandmarkSet();
            set.Validate(source.PositionCount, landmarks.name);
            var (sp, st) = CoreMesh(source);
            var (tp, tt) = CoreMesh(target);
            var result = MarkerSuggestion.Run(sp, st, set, tp, tt);
            record(markers);
            markers.SetPairs(result.ToMarkerSet());
            return result;
        }
    }
}
