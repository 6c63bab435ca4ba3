using System.Linq;
using ExpressionBasis.Geometry;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.Rendering;

namespace ExpressionBasis.Unity.Tests
{
    public class UnityMeshBuilderTests
    {
        [Test]
        public void CubeWithoutSeamsKeepsOneVertexPerPosition()
        {
            var mesh = UnityMeshBuilder.FromObj(TestMeshes.Cube(false, false), out var layout);
            Assert.That(mesh.vertexCount, Is.EqualTo(8));
            Assert.That(layout.VertexToPosition.OrderBy(p => p), Is.EqualTo(Enumerable.Range(0, 8)), "a permutation: each position once");
            Assert.That(mesh.GetTriangles(0).Length, Is.EqualTo(36));
        }

        [Test]
        public void CubeSplitsAtUvSeams()
        {
            // The cross unwrap gives 14 distinct (position, UV) corners.
            var mesh = UnityMeshBuilder.FromObj(TestMeshes.Cube(true, false), out var layout);
            Assert.That(mesh.vertexCount, Is.EqualTo(14));
            Assert.That(layout.PositionCount, Is.EqualTo(8));
            Assert.That(layout.VertexToPosition.Distinct().Count(), Is.EqualTo(8));
            Assert.That(mesh.uv.Length, Is.EqualTo(14));
        }

        [Test]
        public void CubeSplitsAtNormalSeams()
        {
            // Hard edges: each of the 6 faces has its own 4 corners.
            var mesh = UnityMeshBuilder.FromObj(TestMeshes.Cube(true, true), out var layout);
            Assert.That(mesh.vertexCount, Is.EqualTo(24));
            Assert.That(layout.VertexToPosition.GroupBy(p => p).Select(g => g.Count()), Is.All.EqualTo(3));
        }

        [Test]
        public void HandednessNegatesXAndKeepsFacesOutward()
        {
            var obj = TestMeshes.Cube(true, true);
            var mesh = UnityMeshBuilder.FromObj(obj, out var layout);
            var v = mesh.vertices;
            for (int i = 0; i < v.Length; i++)
            {
                var p = obj.Positions[layout.VertexToPosition[i]];
                Assert.That(v[i].x, Is.EqualTo(-(float)p.X));
                Assert.That(v[i].y, Is.EqualTo((float)p.Y));
                Assert.That(v[i].z, Is.EqualTo((float)p.Z));
            }
            var t = mesh.GetTriangles(0);
            var normals = mesh.normals;
            for (int k = 0; k < t.Length; k += 3)
            {
                // Unity's front faces are clockwise seen from outside in its left-handed frame:
                // the left-handed cross product of the edges then points out of the cube.
                var n = Vector3.Cross(v[t[k + 1]] - v[t[k]], v[t[k + 2]] - v[t[k]]);
                var centroid = (v[t[k]] + v[t[k + 1]] + v[t[k + 2]]) / 3f;
                Assert.That(Vector3.Dot(n, centroid), Is.GreaterThan(0f), $"triangle {k / 3} faces inwards");
                Assert.That(Vector3.Dot(normals[t[k]], centroid), Is.GreaterThan(0f), "the file's normal is mirrored too");
            }
        }

        [Test]
        public void WindingIsReversedAgainstTheCoreTriangles()
        {
            var obj = TestMeshes.Cube(false, false);
            var mesh = UnityMeshBuilder.FromObj(obj, out var layout);
            var t = mesh.GetTriangles(0);
            for (int k = 0; k < t.Length; k += 3)
            {
                Assert.That(layout.VertexToPosition[t[k]], Is.EqualTo(obj.Triangles[k]));
                Assert.That(layout.VertexToPosition[t[k + 1]], Is.EqualTo(obj.Triangles[k + 2]));
                Assert.That(layout.VertexToPosition[t[k + 2]], Is.EqualTo(obj.Triangles[k + 1]));
            }
        }

        [Test]
        public void SmallMeshesUse16BitIndicesAndLargeOnes32Bit()
        {
            Assert.That(UnityMeshBuilder.FromObj(TestMeshes.Grid(4), out _).indexFormat, Is.EqualTo(IndexFormat.UInt16));
            // 256 × 256 quads: 257² = 66,049 vertices, past the 16-bit limit.
            var big = UnityMeshBuilder.FromObj(TestMeshes.Grid(256), out var layout);
            Assert.That(big.vertexCount, Is.EqualTo(66049));
            Assert.That(big.indexFormat, Is.EqualTo(IndexFormat.UInt32));
            Assert.That(big.GetTriangles(0).Max(), Is.EqualTo(66048));
        }

        [Test]
        public void MaterialsBecomeSubmeshes()
        {
            var obj = Meshes.ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl skin\nf 1 2 3\nusemtl eyes\nf 2 4 3\n", "two.obj");
            var mesh = UnityMeshBuilder.FromObj(obj, out var layout);
            Assert.That(mesh.subMeshCount, Is.EqualTo(2));
            Assert.That(layout.SubMeshMaterials, Is.EqualTo(new[] { "skin", "eyes" }));
            Assert.That(mesh.GetTriangles(1).Length, Is.EqualTo(3));
        }
    }
}
