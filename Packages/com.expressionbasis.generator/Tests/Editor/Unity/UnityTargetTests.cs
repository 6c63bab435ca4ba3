using System.Linq;
using ExpressionBasis.Geometry;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.Tests
{
    /// <summary>Materials per submesh, blendshapes added to a mesh that already has some, and a
    /// Unity mesh target kept whole (a copy with everything, plus the new shapes). (The player's
    /// by-name test is in Tests/Runtime/ExpressionBasisPlayerTests.)</summary>
    public class UnityTargetTests
    {
        static Mesh Triangle(params string[] shapes)
        {
            var mesh = new Mesh { name = "tri" };
            mesh.SetVertices(new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0) });
            mesh.SetTriangles(new[] { 0, 1, 2 }, 0);
            foreach (var s in shapes) mesh.AddBlendShapeFrame(s, 100f, Delta(s.Length), null, null);
            return mesh;
        }

        static Vector3[] Delta(float x) => new[] { new Vector3(x, 0, 0), new Vector3(x, 0, 0), new Vector3(x, 0, 0) };

        static Vector3[] Frame(Mesh m, int shape, int frame)
        {
            var d = new Vector3[m.vertexCount];
            m.GetBlendShapeFrameVertices(shape, frame, d, null, null);
            return d;
        }

        [Test]
        public void EverySubmeshGetsAMaterial()
        {
            var skin = new Material(Shader.Find("Hidden/Internal-Colored"));
            var fallback = new Material(Shader.Find("Hidden/Internal-Colored"));
            var m = MaterialSlots.For(11, new[] { skin }, fallback);
            Assert.That(m, Has.Length.EqualTo(11));
            Assert.That(m[0], Is.SameAs(skin));
            Assert.That(m.Skip(1), Is.All.SameAs(fallback));
            Assert.That(MaterialSlots.For(0, null, fallback), Has.Length.EqualTo(1), "a mesh always has one material slot");
        }

        [Test]
        public void NewShapesReplaceThoseOfTheSameNameAndKeepTheOthers()
        {
            var mesh = Triangle("blink");
            mesh.AddBlendShapeFrame("blink", 200f, Delta(9), null, null); // a second frame
            mesh.AddBlendShapeFrame("smile", 100f, Delta(1), null, null);
            mesh.AddBlendShapeFrame("jaw", 100f, Delta(3), null, null);
            Assert.That(BlendShapeMerge.Existing(mesh, new[] { "smile", "pout" }), Is.EqualTo(new[] { "smile" }));

            BlendShapeMerge.Apply(mesh, new[] { "smile", "pout" }, new[] { Delta(7), Delta(8) }, new Vector3[][] { null, null }, 100f);
            Assert.That(Enumerable.Range(0, mesh.blendShapeCount).Select(mesh.GetBlendShapeName), Is.EqualTo(new[] { "blink", "smile", "jaw", "pout" }),
                "replaced in place, new ones appended");
            Assert.That(mesh.GetBlendShapeFrameCount(0), Is.EqualTo(2), "a kept shape keeps all its frames");
            Assert.That(mesh.GetBlendShapeFrameWeight(0, 1), Is.EqualTo(200f));
            Assert.That(Frame(mesh, 0, 1)[0].x, Is.EqualTo(9f));
            Assert.That(mesh.GetBlendShapeFrameCount(1), Is.EqualTo(1), "a replaced shape has only the new frame");
            Assert.That(Frame(mesh, 1, 0)[0].x, Is.EqualTo(7f));
            Assert.That(Frame(mesh, 2, 0)[0].x, Is.EqualTo(3f));
            Assert.That(Frame(mesh, 3, 0)[0].x, Is.EqualTo(8f));
        }

        [Test]
        public void UnityMeshTargetIsCopiedWithEverythingAndTheNewShapes()
        {
            var target = Triangle("blink", "smile");
            target.uv = new[] { new Vector2(0, 0), new Vector2(1, 0), new Vector2(0, 1) };
            target.bindposes = new[] { Matrix4x4.identity, Matrix4x4.identity };
            var welded = MeshWelder.Weld(target);
            var moved = welded.Positions.Select(p => p + new Vec3(0, 1, 0)).ToArray();

            var result = UnityMeshBuilder.CopyWithBlendShapes(target, "tri Expression Basis", welded.Layout, welded.Positions, welded.Triangles,
                new[] { moved }, new[] { "smile" });
            Assert.That(result, Is.Not.SameAs(target));
            Assert.That(result.name, Is.EqualTo("tri Expression Basis"));
            Assert.That(result.bindposes, Has.Length.EqualTo(2), "skinning data kept");
            Assert.That(result.uv, Is.EqualTo(target.uv));
            Assert.That(result.GetTriangles(0), Is.EqualTo(target.GetTriangles(0)));
            Assert.That(Enumerable.Range(0, result.blendShapeCount).Select(result.GetBlendShapeName), Is.EqualTo(new[] { "blink", "smile" }));
            Assert.That(Frame(result, 1, 0).Select(d => d.y), Is.All.EqualTo(1f), "smile replaced by the transferred shape");
            Assert.That(Frame(result, 0, 0).Select(d => d.x), Is.All.EqualTo(5f), "blink kept");
            Assert.That(Frame(target, 1, 0).Select(d => d.x), Is.All.EqualTo(5f), "the target mesh itself is unchanged");
        }
    }
}
