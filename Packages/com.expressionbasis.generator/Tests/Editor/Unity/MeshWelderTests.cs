using System.Linq;
using ExpressionBasis.Geometry;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    public class MeshWelderTests
    {
        [Test]
        public void WeldingASplitCubeGivesBackItsEightPositions()
        {
            var obj = TestMeshes.Cube(true, true);
            var mesh = UnityMeshBuilder.FromObj(obj, out _);
            var welded = MeshWelder.Weld(mesh);
            Assert.That(mesh.vertexCount, Is.EqualTo(24));
            Assert.That(welded.Positions.Length, Is.EqualTo(8));
            Assert.That(welded.Layout.VertexToPosition.Length, Is.EqualTo(24));
            Assert.That(welded.Triangles.Length, Is.EqualTo(obj.Triangles.Length));
        }

        [Test]
        public void WeldingUndoesTheHandednessConversion()
        {
            // Welded positions and triangles are back in the OBJ's frame, so the math sees
            // the same mesh whether the target came as an OBJ file or as a Unity mesh. (The cube has one
            // material, so its single submesh keeps the core's triangle order; with several
            // usemtl groups the submeshes reorder the triangles.)
            var obj = TestMeshes.Cube(true, false);
            var welded = MeshWelder.Weld(UnityMeshBuilder.FromObj(obj, out _));
            for (int t = 0; t < welded.Triangles.Length; t++)
            {
                var w = welded.Positions[welded.Triangles[t]];
                var o = obj.Positions[obj.Triangles[t]];
                Assert.That((w - o).Length, Is.LessThan(1e-7), $"corner {t}");
            }
        }

        [Test]
        public void DeltasWrittenBackReachEveryCopy()
        {
            var mesh = UnityMeshBuilder.FromObj(TestMeshes.Cube(true, true), out _);
            var welded = MeshWelder.Weld(mesh);
            var shape = welded.Positions.Select(p => p + new Vec3(1, 0, 0)).ToArray();
            UnityMeshBuilder.AddBlendShapes(mesh, welded.Layout, welded.Positions, welded.Triangles, new[] { shape }, new[] { "shift" });
            var dv = new Vector3[mesh.vertexCount];
            mesh.GetBlendShapeFrameVertices(0, 0, dv, null, null);
            Assert.That(dv.Select(d => d.x), Is.All.EqualTo(-1f));
        }

        [Test]
        public void NegativeAndPositiveZeroAreOnePosition()
        {
            var layout = new UnityMeshLayout { Vertices = new[] { new Vector3(0f, 1, 2), new Vector3(-0f, 1, 2), new Vector3(1, 1, 2) } };
            layout.SubMeshes.Add(new[] { 0, 1, 2 });
            var welded = MeshWelder.Weld(layout);
            Assert.That(welded.Positions.Length, Is.EqualTo(2));
        }
    }
}
