using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The window's preview: sliders drive blendshapes by name, and what it owns is
    /// destroyed (the source mesh it is given is built for the preview alone; the target is the
    /// saved asset and stays).</summary>
    public class ExpressionPreviewTests
    {
        static Mesh Triangle(string name)
        {
            var mesh = new Mesh { name = name };
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0) });
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            return mesh;
        }

        [Test]
        public void PreviewDestroysTheSourceMeshItWasGivenButNotTheTarget()
        {
            var preview = new ExpressionPreview();
            var source = Triangle("Source (preview)");
            var target = Triangle("target asset");
            preview.SetMeshes(source, target, new[] { "smile" });
            var again = Triangle("Source (preview) 2");
            preview.SetMeshes(again, target, new[] { "smile" });
            Assert.That(source == null, Is.True, "the first source mesh is destroyed when the preview gets new meshes");
            Assert.That(target == null, Is.False, "the target is the saved asset: never destroyed");
            preview.Dispose();
            Assert.That(again == null, Is.True, "Dispose destroys the source mesh too");
            Assert.That(target == null, Is.False);
            Assert.That(preview.HasMeshes, Is.False, "nothing left to draw after Dispose");
        }

        [Test]
        public void PreviewSlidersDriveTheNewShapesNotTheTargetsOwn()
        {
            // A Unity mesh target after Generate: the artist's shape first, the expression after it.
            var target = Triangle("target asset");
            target.AddBlendShapeFrame("artist_brow", 100f, new[] { new Vector3(0, 0, 5), Vector3.zero, Vector3.zero }, null, null);
            target.AddBlendShapeFrame("smile", 100f, new[] { new Vector3(0, 2, 0), Vector3.zero, Vector3.zero }, null, null);
            var source = Triangle("Source (preview)");
            source.AddBlendShapeFrame("smile", 100f, new[] { new Vector3(0, 3, 0), Vector3.zero, Vector3.zero }, null, null);
            var preview = new ExpressionPreview();
            preview.SetMeshes(source, target, new[] { "smile" });
            preview.Pose(new[] { 100f });
            Assert.That(preview.TargetShown.vertices[0], Is.EqualTo(new Vector3(0, 2, 0)), "the slider moves the target's smile, not artist_brow");
            Assert.That(preview.SourceShown.vertices[0], Is.EqualTo(new Vector3(0, 3, 0)));
            preview.Dispose();
        }
    }
}
