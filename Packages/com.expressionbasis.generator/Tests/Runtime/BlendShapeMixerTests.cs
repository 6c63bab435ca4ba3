using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    public class BlendShapeMixerTests
    {
        /// <summary>A triangle with the artist's own shape first and two generated ones after it,
        /// as a Unity mesh target comes out of Generate.</summary>
        static Mesh Target()
        {
            var mesh = new Mesh();
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0) });
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            mesh.AddBlendShapeFrame("artist_brow", 100f, new[] { new Vector3(0, 0, 5), Vector3.zero, Vector3.zero }, null, null);
            mesh.AddBlendShapeFrame("smile", 100f, new[] { new Vector3(0, 2, 0), Vector3.zero, Vector3.zero }, null, null);
            mesh.AddBlendShapeFrame("jaw", 100f, new[] { new Vector3(4, 0, 0), Vector3.zero, Vector3.zero }, null, null);
            return mesh;
        }

        [Test]
        public void WeightsDriveTheShapesOfTheirNamesNotOfTheirPositions()
        {
            var mixed = BlendShapeMixer.Mix(Target(), new[] { "smile", "jaw" }, new List<float> { 50f, 25f });
            Assert.That(mixed[0].z, Is.EqualTo(0f), "the artist's own shape does not move");
            Assert.That(mixed[0].y, Is.EqualTo(1f).Within(1e-6f), "smile at 50");
            Assert.That(mixed[0].x, Is.EqualTo(1f).Within(1e-6f), "jaw at 25");
        }

        [Test]
        public void UnknownNamesMoveNothingAndNamesMatchIgnoringCase()
        {
            var mesh = Target();
            var mixed = BlendShapeMixer.Mix(mesh, new[] { "pout", "SMILE" }, new List<float> { 100f, 100f });
            Assert.That(mixed[0], Is.EqualTo(new Vector3(0, 2, 0)));
            Assert.That(mixed[1], Is.EqualTo(mesh.vertices[1]));
        }
    }
}
