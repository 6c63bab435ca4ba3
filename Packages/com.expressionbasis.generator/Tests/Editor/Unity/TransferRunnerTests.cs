using System;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using NUnit.Framework;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The window's transfer from OBJ files to a Unity mesh with blendshapes, on the
    /// core's procedural sample.</summary>
    public class TransferRunnerTests : SampleFolderTests
    {


        [Test]
        public void ObjTargetBecomesAMeshWithOneBlendShapePerExpression()
        {
            var q = Request();
            q.ObjOutputFiles.Add(Path.Combine(_dir, "out", q.ShapeNames[0] + ".obj"));
            var outcome = new TransferRunner().Run(q, CancellationToken.None);
            var mesh = OutputWriter.BuildMesh(outcome, q.ShapeNames, "target");
            Assert.That(mesh.blendShapeCount, Is.EqualTo(q.ShapeFiles.Count));
            Assert.That(Enumerable.Range(0, mesh.blendShapeCount).Select(mesh.GetBlendShapeName), Is.EqualTo(q.ShapeNames));

            // The blendshape at full weight reproduces the solved positions, mirrored into Unity.
            var dv = new Vector3[mesh.vertexCount];
            mesh.GetBlendShapeFrameVertices(0, 0, dv, null, null);
            var v = mesh.vertices;
            var solved = outcome.Result.Shapes[0];
            for (int i = 0; i < v.Length; i++)
            {
                var p = solved[outcome.TargetLayout.VertexToPosition[i]];
                Assert.That(v[i].x + dv[i].x, Is.EqualTo(-(float)p.X).Within(1e-4f));
                Assert.That(v[i].y + dv[i].y, Is.EqualTo((float)p.Y).Within(1e-4f));
            }
            Assert.That(dv.Max(d => d.sqrMagnitude), Is.GreaterThan(0f), "the expression moves the target");
            var written = ObjMesh.Read(q.ObjOutputFiles[0]);
            Assert.That(written.VertexCount, Is.EqualTo(solved.Length));
        }

        [Test]
        public void UnityMeshInTheFilesVertexOrderGivesTheSameResultAsTheObj()
        {
            var q = Request();
            var fromObj = new TransferRunner().Run(q, CancellationToken.None);
            // A Unity mesh whose vertices are the OBJ's positions in file order (mirrored, as
            // Unity's import does), so welding gives vertex i ↔ OBJ vertex i.
            var obj = ObjMesh.Read(q.TargetObjFile);
            var t = (int[])obj.Triangles.Clone();
            Handedness.ReverseWinding(t);
            var mesh = new Mesh();
            mesh.SetVertices(obj.Positions.Select(Handedness.ToUnity).ToArray());
            mesh.SetTriangles(t, 0);
            q.TargetMesh = MeshWelder.Weld(mesh);
            q.TargetObjFile = null;
            var fromMesh = new TransferRunner().Run(q, CancellationToken.None);
            double worst = 0;
            for (int i = 0; i < fromObj.Result.Shapes[0].Length; i++)
                worst = Math.Max(worst, (fromObj.Result.Shapes[0][i] - fromMesh.Result.Shapes[0][i]).Length);
            Assert.That(worst, Is.LessThan(1e-4), "float storage of the Unity mesh is the only difference");
        }

        [Test]
        public void UnityMeshInAnotherVertexOrderNeedsMarkers()
        {
            // Split at seams, a mesh's vertices come in corner order, not the file's: without
            // markers the transfer must refuse rather than pair unrelated vertices.
            var q = Request();
            q.TargetMesh = MeshWelder.Weld(UnityMeshBuilder.FromObj(ObjMesh.Read(q.TargetObjFile), out _));
            q.TargetObjFile = null;
            Assert.That(() => new TransferRunner().Run(q, CancellationToken.None),
                        Throws.TypeOf<InputException>().With.Message.Contains("correspondence markers"));
        }

        [Test]
        public void DifferentTopologyWithoutMarkersSaysMarkersAreRequired()
        {
            var q = Request();
            var small = Path.Combine(_dir, "tri.obj");
            File.WriteAllText(small, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
            q.TargetObjFile = small;
            Assert.That(() => new TransferRunner().Run(q, CancellationToken.None),
                        Throws.TypeOf<InputException>().With.Message.Contains("markers are required"));
        }

        [Test]
        public void BadObjErrorNamesFileAndLine()
        {
            var q = Request();
            File.WriteAllText(q.ShapeFiles[0], "v 0 0 0\nv 1,5 0 0\n");
            var e = Assert.Throws<ObjFormatException>(() => new TransferRunner().Run(q, CancellationToken.None));
            Assert.That(ErrorText.Describe(new AggregateException(e)), Does.Contain(":2:"));
            Assert.That(e.Line, Is.EqualTo(2));
        }

        [Test]
        public void CancelBeforeTheSolveWritesNothing()
        {
            var q = Request();
            var output = Path.Combine(_dir, "out", "x.obj");
            q.ObjOutputFiles.Add(output);
            var cancel = new CancellationTokenSource();
            cancel.Cancel();
            Assert.That(() => new TransferRunner().Run(q, cancel.Token), Throws.InstanceOf<OperationCanceledException>());
            Assert.That(File.Exists(output), Is.False);
        }
    }
}
