using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>Pieces without fixed vertices, degenerate triangles and unreferenced vertices.</summary>
    public class RobustnessTests
    {
        /// <summary>Two disjoint grids; the expression moves every vertex of both.</summary>
        static (ObjMesh mesh, Vec3[] shape) TwoPieces()
        {
            var (a, fa) = Procedural.Grid(8, new Vec3(0, 0, 0), 1);
            var (b, fb) = Procedural.Grid(6, new Vec3(3, 0, 0), 1);
            int offset = a.Count;
            var positions = a.Concat(b).ToList();
            var faces = fa.Concat(fb.Select(f => f.Select(i => i + offset).ToArray())).ToList();
            var mesh = ObjMesh.FromFaces("two-pieces", positions, faces);
            var shape = positions.Select(p => p + new Vec3(0.1 * p.Y, 0.05, 0.2 * p.X * p.X)).ToArray();
            return (mesh, shape);
        }

        [Test]
        public void DisjointPiecesEachGetAnAnchorAndSolveWithoutASingularMatrix()
        {
            var (mesh, shape) = TwoPieces();
            var target = mesh.Positions.Select(p => 2.0 * p + new Vec3(1, 2, 3)).ToArray();
            var result = DeformationTransfer.Run(Procedural.SameTopology(mesh, new[] { shape }, target), new TransferOptions { Pin = false });
            Assert.That(result.ComponentCount, Is.EqualTo(2));
            Assert.That(result.AnchorCount, Is.EqualTo(2));
            MeshAssert.Close(result.Shapes[0], shape.Select(p => 2.0 * p + new Vec3(1, 2, 3)).ToArray(), 1e-6, "two pieces");
        }

        [Test]
        public void AnchorFollowsTheLocalDeformationNotTheRawSourceDisplacement()
        {
            // Published implementations put the anchor at target + source displacement; for a
            // target twice the size that halves the motion of a piece with no still vertex.
            var (mesh, shape) = TwoPieces();
            var target = mesh.Positions.Select(p => 2.0 * p).ToArray();
            var result = DeformationTransfer.Run(Procedural.SameTopology(mesh, new[] { shape }, target), new TransferOptions { Pin = false, Align = false });
            var expected = shape.Select(p => 2.0 * p).ToArray();
            MeshAssert.Close(result.Shapes[0], expected, 1e-6, "anchor displacement scaled by the local deformation");
        }

        [Test]
        public void DegenerateTrianglesAndUnreferencedVerticesGiveFiniteResults()
        {
            var (grid, faces) = Procedural.Grid(6, Vec3.Zero, 1);
            var positions = grid.ToList();
            // A zero-area triangle (three collinear points, one repeated) and an unreferenced vertex.
            positions.Add(new Vec3(2, 0, 0));
            positions.Add(new Vec3(2, 1, 0));
            positions.Add(new Vec3(2, 2, 0)); // collinear with the two before
            positions.Add(new Vec3(5, 5, 5)); // unreferenced
            int n = grid.Count;
            faces.Add(new[] { n, n + 1, n + 2 });
            faces.Add(new[] { 0, 0, 1 });
            var mesh = ObjMesh.FromFaces("degenerate", positions, faces);
            var shape = positions.Select(p => p + new Vec3(0, 0, 0.3 * p.X)).ToArray();
            // The expression collapses a good triangle to zero area too.
            shape[1] = shape[0];
            var result = DeformationTransfer.Run(Procedural.SameTopology(mesh, new[] { shape }, mesh.Positions.ToArray()));
            MeshAssert.AllFinite(result.Shapes[0], "degenerate mesh");
            Assert.That(result.DegenerateTargetTriangles, Is.EqualTo(2));
            Assert.That(result.IsolatedCount, Is.EqualTo(4), "the collinear triangle's three vertices and the unreferenced one");
            // An isolated vertex takes its own source displacement (the target is the source here).
            Assert.That((result.Shapes[0][n + 3] - shape[n + 3]).Length, Is.LessThan(1e-12));
        }

        [Test]
        public void ExpressionsThatMoveNothingGiveTheTargetNeutral()
        {
            // Every vertex is pinned: there is nothing to solve, and that must not be an error.
            var source = Procedural.SourceNeutral();
            var target = Samples.SampleHead.Neutral(Samples.SampleHead.TargetProportions, "t").Positions;
            var result = DeformationTransfer.Run(Procedural.SameTopology(source, new[] { source.Positions.ToArray() }, target));
            Assert.That(result.FreeVertexCount, Is.EqualTo(0));
            Assert.That(result.Shapes[0], Is.EqualTo(target));
        }

        [Test]
        public void ExpressionWithZeroAreaTrianglesStaysFinite()
        {
            var (grid, faces) = Procedural.Grid(5, Vec3.Zero, 1);
            var mesh = ObjMesh.FromFaces("g", grid, faces);
            var shape = grid.ToArray();
            for (int i = 0; i < 6; i++) shape[i] = new Vec3(0, 0, 0); // a row collapsed to a point
            var result = DeformationTransfer.Run(Procedural.SameTopology(mesh, new[] { shape }, grid.Select(p => 1.3 * p).ToArray()), new TransferOptions { Pin = false });
            MeshAssert.AllFinite(result.Shapes[0], "collapsed expression");
        }
    }
}
