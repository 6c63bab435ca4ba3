using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;
using NUnit.Framework;
using static ExpressionBasis.Tests.Transfer.SliverGrid;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// The deformation F that moves an anchor (the one held vertex of a piece with no still
    /// vertex) and an isolated vertex by F times the source's displacement (issue 7, "Hardening").
    /// </summary>
    public class AnchorDeformationTests
    {
        /// <summary>A thin triangle that stays in the sum (0.1, 0.05), then the sines.</summary>
        static IEnumerable<double> AnchorSines => new[] { 1e-1, 5e-2 }.Concat(Sines);

        [TestCaseSource(nameof(AnchorSines))]
        public void SliverBesideTheAnchorDoesNotMoveThePiece(double sine)
        {
            // Without pinning the grid is held by one anchor, the vertex nearest its centroid,
            // (6, 6). The sliver has the anchor as a corner, and its apex, moved to make it, also
            // distorts the anchor's other triangles: the anchor's F must not read either as a
            // deformation of the piece. Onto the grid itself the transfer is the expression.
            var (grid, triangles) = Grid();
            var target = Sliver(grid, 6, 6, sine);
            var shape = Everywhere(grid);
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = grid, SourceTriangles = triangles, SourceShapes = new[] { shape },
                TargetNeutral = target, TargetTriangles = triangles,
            }, new TransferOptions { Pin = false });
            Assert.That(result.AnchorCount, Is.EqualTo(1));
            var ring = OneRing(triangles, grid.Length, Id(6, 6), Id(7, 6), Id(7, 7));
            Assert.That(DeviationOutside(result.Shapes[0], shape, grid, ring), Is.LessThanOrEqualTo(Allowed), $"sine {sine}");
        }

        [Test]
        public void VertexOnlyInADegenerateTriangleFollowsTheTargetsScale()
        {
            // A vertex on a boundary edge, joined to the grid only by the zero-area triangle it
            // makes with that edge, is isolated: no used triangle determines it. On a target twice
            // the source's size (no alignment to say so) it must move twice as far, as the rest.
            var (grid, faces) = Procedural.Grid(6, Vec3.Zero, 1);
            var positions = grid.ToList();
            int m = positions.Count;
            positions.Add(0.5 * (grid[2] + grid[3])); // on the edge (2, 3) of the bottom row
            faces.Add(new[] { 2, m, 3 });
            var mesh = ObjMesh.FromFaces("cap", positions, faces);
            var shape = positions.Select(p => p + new Vec3(0.1 * p.Y, 0.05 * p.X, 0.2 * p.X * p.X)).ToArray();
            var target = positions.Select(p => 2.0 * p).ToArray();
            var result = DeformationTransfer.Run(Procedural.SameTopology(mesh, new[] { shape }, target), new TransferOptions { Pin = false, Align = false });
            Assert.That(result.IsolatedCount, Is.EqualTo(1));
            var expected = shape.Select(p => 2.0 * p).ToArray();
            MeshAssert.Close(result.Shapes[0], expected, 1e-6, "isolated vertex on a target twice the size");
        }
    }
}
