using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Tests.Correspondence
{
    /// <summary>Small, valid maps to tamper with.</summary>
    internal static class MapFixtures
    {
        /// <summary>The fingerprint of a one-triangle mesh.</summary>
        public static MeshFingerprint OneTriangle => MeshFingerprint.Of(3, new[] { 0, 1, 2 });

        /// <summary>A valid map between two one-triangle meshes.</summary>
        public static MeshCorrespondence OneTriangleMap()
        {
            var f = OneTriangle;
            return new MeshCorrespondence
            {
                Alignment = new SimilarityTransform(2, Mat3.Identity, new Vec3(0.5, 0, 0)),
                Map = new TriangleMap(new[] { 0 }, new[] { 0 }, null, 1, 1),
                Vertices = new VertexCorrespondence(new[] { 0, 1, 2, 3 }, new[] { 0, 1, 2 }, new[] { 1.0, 1.0, 1.0 }),
                Source = f,
                Target = f,
                DeformedSource = new[] { new Vec3(0, 0, 0), new Vec3(1, 0, 0), new Vec3(0, 1, 0) },
            };
        }
    }
}
