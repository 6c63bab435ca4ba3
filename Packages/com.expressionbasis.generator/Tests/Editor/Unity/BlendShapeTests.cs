using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    public class BlendShapeTests
    {
        static Vec3[] Moved(Vec3[] p, int index, Vec3 by)
        {
            var q = (Vec3[])p.Clone();
            q[index] += by;
            return q;
        }

        [Test]
        public void EveryCopyOfAPositionGetsItsDelta()
        {
            var obj = TestMeshes.Cube(true, true);
            var mesh = UnityMeshBuilder.FromObj(obj, out var layout);
            var shape = Moved(obj.Positions, 3, new Vec3(0.25, 0.5, -0.125));
            UnityMeshBuilder.AddBlendShapes(mesh, layout, obj.Positions, obj.Triangles, new[] { shape }, new[] { "raise" });

            Assert.That(mesh.blendShapeCount, Is.EqualTo(1));
            Assert.That(mesh.GetBlendShapeName(0), Is.EqualTo("raise"));
            Assert.That(mesh.GetBlendShapeFrameCount(0), Is.EqualTo(1));
            Assert.That(mesh.GetBlendShapeFrameWeight(0, 0), Is.EqualTo(100f));
            var dv = new Vector3[mesh.vertexCount];
            var dn = new Vector3[mesh.vertexCount];
            mesh.GetBlendShapeFrameVertices(0, 0, dv, dn, null);
            int copies = 0;
            for (int v = 0; v < dv.Length; v++)
            {
                if (layout.VertexToPosition[v] == 3)
                {
                    copies++;
                    Assert.That(dv[v].x, Is.EqualTo(-0.25f), "x is mirrored");
                    Assert.That(dv[v].y, Is.EqualTo(0.5f));
                    Assert.That(dv[v].z, Is.EqualTo(-0.125f));
                }
                else Assert.That(dv[v].sqrMagnitude, Is.EqualTo(0f));
            }
            Assert.That(copies, Is.EqualTo(3));
        }

        [Test]
        public void DeltaNormalsFollowTheShape()
        {
            // Lifting the middle vertex of a flat grid tilts the normals around it.
            var grid = TestMeshes.Grid(2);
            var mesh = UnityMeshBuilder.FromObj(grid, out var layout);
            var shape = Moved(grid.Positions, 4, new Vec3(0, 0, 1));
            UnityMeshBuilder.AddBlendShapes(mesh, layout, grid.Positions, grid.Triangles, new[] { shape }, new[] { "bump" });
            var dn = new Vector3[mesh.vertexCount];
            mesh.GetBlendShapeFrameVertices(0, 0, new Vector3[mesh.vertexCount], dn, null);
            Assert.That(dn[0].sqrMagnitude, Is.GreaterThan(1e-4f), "a neighbour of the lifted vertex tilts");
            var neutral = MeshAdjacency.VertexNormals(grid.Positions, grid.Triangles);
            Assert.That(neutral[4].Z, Is.EqualTo(1.0).Within(1e-12), "the grid faces +z in the core's frame");
        }

        [Test]
        public void MixerAddsWeightedDeltas()
        {
            var grid = TestMeshes.Grid(1);
            var mesh = UnityMeshBuilder.FromObj(grid, out var layout);
            var a = Moved(grid.Positions, 0, new Vec3(0, 0, 1));
            var b = Moved(grid.Positions, 0, new Vec3(0, 2, 0));
            UnityMeshBuilder.AddBlendShapes(mesh, layout, grid.Positions, grid.Triangles, new[] { a, b }, new[] { "a", "b" });
            var mixed = BlendShapeMixer.Mix(mesh, new[] { "a", "b" }, new List<float> { 50f, 25f });
            int v0 = System.Array.IndexOf(layout.VertexToPosition, 0);
            Assert.That(mixed[v0].z, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(mixed[v0].y, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(mixed.Where((p, i) => i != v0).Select(p => p.z), Is.All.EqualTo(0f));
        }
    }
}
