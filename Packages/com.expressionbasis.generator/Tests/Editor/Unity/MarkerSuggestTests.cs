using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Landmarks;
using ExpressionBasis.Samples;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The marker tool's Suggest markers through the Unity stand-in: the template's
    /// landmarks asset, the shown meshes as the core sees them, the asset filled in one recorded
    /// change, a dragged dot, and the correspondence cache's key following the markers.</summary>
    public class MarkerSuggestTests
    {
        /// <summary>The sample head's grid points that the other tessellation shares (as the different-topology tests use them).</summary>
        static TemplateLandmarks Landmarks(out MarkerSet truth)
        {
            truth = DifferentTopologyRunnerTests.GridMarkers().ToMarkerSet();
            var asset = ScriptableObject.CreateInstance<TemplateLandmarks>();
            var set = new LandmarkSet(truth.Pairs.Select((p, i) => new Landmark("point_" + i, p.Source)));
            asset.LoadJson(set.ToJson(), "landmarks.json");
            return asset;
        }

        [Test]
        public void TheLandmarksAssetReadsTheLandmarksFile()
        {
            var asset = Landmarks(out var truth);
            Assert.That(asset.Count, Is.EqualTo(truth.Pairs.Count));
            Assert.That(asset.ToLandmarkSet().Landmarks.Select(l => l.Vertex), Is.EqualTo(truth.Pairs.Select(p => p.Source)));
            Assert.Throws<MarkerException>(() => asset.LoadJson("{\"format\": \"x\"}", "bad.json"));
            Assert.That(asset.Count, Is.EqualTo(truth.Pairs.Count), "a bad file changes nothing");
        }

        [Test]
        public void SuggestFillsTheMarkersOnceUndoablyAndADraggedDotMoves()
        {
            var landmarks = Landmarks(out var truth);
            UnityMeshBuilder.FromObj(SampleHead.Neutral(SampleHead.SourceProportions, "source"), out var source);
            UnityMeshBuilder.FromObj(SampleHead.Neutral(DifferentTopologyRunnerTests.Other, "other"), out var target);
            var (positions, triangles) = MarkerSuggest.CoreMesh(target);
            Assert.That(positions.Length, Is.EqualTo(target.PositionCount));
            Assert.That(triangles.Max(), Is.LessThan(target.PositionCount));

            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            markers.Add(new MarkerPair(0, 0, "old"));
            var recorded = new List<CorrespondenceMarkers>();
            var result = MarkerSuggest.Fill(markers, landmarks, source, target, recorded.Add);
            Assert.That(recorded, Has.Count.EqualTo(1), "one Undo record, before the change");
            Assert.That(markers.Pairs.Select(p => p.Name), Is.EqualTo(landmarks.ToLandmarkSet().Landmarks.Select(l => l.Name)));
            Assert.That(markers.Pairs.All(p => p.Confidence.HasValue));
            // The same grid points exist on both: the suggestion is the truth (the meshes are in Unity's frame, x mirrored, for both).
            int right = markers.Pairs.Where((p, i) => p.Target == truth.Pairs[i].Target).Count();
            TestContext.WriteLine($"{right} of {truth.Pairs.Count} suggested on the true vertex; pose residual {result.Pose.Residual:E2}");
            Assert.That(right, Is.GreaterThanOrEqualTo(truth.Pairs.Count * 9 / 10));

            var before = CorrespondenceCache.Key(MarkerSuggest.CoreMesh(source).positions, MarkerSuggest.CoreMesh(source).triangles, positions, triangles,
                                                 markers.ToMarkerSet(), new CorrespondenceOptions());
            recorded.Clear();
            int moved = markers.Pairs[3].Target == 7 ? 8 : 7;
            Assert.That(MarkerEdits.MoveTarget(markers, 3, moved, recorded.Add), Is.True);
            Assert.That(MarkerEdits.MoveTarget(markers, 3, moved, recorded.Add), Is.False, "no change, no record");
            Assert.That(recorded, Has.Count.EqualTo(1));
            Assert.That(markers.Pairs[3].Target, Is.EqualTo(moved));
            Assert.That(markers.Pairs[3].Name, Is.EqualTo("point_3"));
            Assert.That(markers.Pairs[3].Confidence, Is.Null, "placed by hand now");
            var after = CorrespondenceCache.Key(MarkerSuggest.CoreMesh(source).positions, MarkerSuggest.CoreMesh(source).triangles, positions, triangles,
                                                markers.ToMarkerSet(), new CorrespondenceOptions());
            Assert.That(after, Is.Not.EqualTo(before), "the cached correspondence is not reused for moved markers");
        }

        [Test]
        public void SuggestWithoutLandmarksSaysWhatIsMissing()
        {
            UnityMeshBuilder.FromObj(SampleHead.Neutral(SampleHead.SourceProportions, "source"), out var layout);
            var markers = ScriptableObject.CreateInstance<CorrespondenceMarkers>();
            var e = Assert.Throws<System.ArgumentException>(() => MarkerSuggest.Fill(markers, null, layout, layout, m => { }));
            Assert.That(e.Message, Does.Contain("Template Landmarks"));
        }

        [Test]
        public void SuggestedConfidenceSurvivesTheAsset()
        {
            var pair = new SerializedMarkerPair(new MarkerPair(1, 2, "nose_tip", 0.25)).ToCore();
            Assert.That(pair.Confidence, Is.EqualTo(0.25));
            Assert.That(new SerializedMarkerPair(new MarkerPair(1, 2)).ToCore().Confidence, Is.Null);
            Assert.That(default(SerializedMarkerPair).ToCore().Confidence, Is.Null, "an asset saved before confidences reads as none");
        }
    }
}
