using System;
using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>Two source vertices that a source shape brings together although they are apart
    /// in the neutral (the upper and lower eyelid in a blink, the lips in mouthClose).</summary>
    public readonly struct ContactPair
    {
        public readonly int A, B;
        /// <summary>|x_a − x_b| in the source neutral and in the shape.</summary>
        public readonly double NeutralDistance, ShapeDistance;

        public ContactPair(int a, int b, double neutralDistance, double shapeDistance)
        {
            A = a; B = b; NeutralDistance = neutralDistance; ShapeDistance = shapeDistance;
        }

        /// <summary>How much of the neutral gap the shape closes: 1 − shape / neutral distance.</summary>
        public double Closure => NeutralDistance > 0 ? 1 - ShapeDistance / NeutralDistance : 0;
    }

    /// <summary>
    /// Finds the contact pairs of one source shape. The rule: vertices a and b with
    /// |x_a − x_b| in the neutral above <see cref="ClosureOptions.MinNeutralGap"/> × diagonal (apart),
    /// and in the shape at most <see cref="ClosureOptions.MaxGapRatio"/> × their neutral distance and at
    /// most <see cref="ClosureOptions.ContactTolerance"/> × diagonal (touching), where at least one of
    /// them moves, found with a hash grid over the shape's positions; and on two surfaces rather
    /// than one surface compressed: the shortest path along the neutral's edges from a to b is
    /// at least <see cref="ClosureOptions.MinSurfaceRatio"/> × their neutral distance, the distance
    /// capped at <see cref="ClosureOptions.SurfaceSearchCap"/> × diagonal so that the search stays
    /// local (or there is no path: two pieces). Vertex normals do not tell the two apart on a face: the ICT eyelids'
    /// margins, which meet in a blink, face the same way (dot up to 0.9). Both vertices are in the
    /// same connected piece unless <see cref="ClosureOptions.AcrossPieces"/>: the ICT head's layers
    /// (lashes, eye occlusion, lacrimal fluid) lie close over the face and would count by the
    /// thousand, while lids and lips are each one piece with the face. Each vertex is in at most
    /// one pair: the candidates are taken greedily, smallest ratio of shape to neutral distance first.
    /// </summary>
    public static class ContactPairs
    {
        /// <summary>The contact pairs of one shape (for many shapes of one neutral, make one
        /// <see cref="ContactSearch"/> and call its <see cref="ContactSearch.Find"/>).</summary>
        public static List<ContactPair> Find(Vec3[] neutral, Vec3[] shape, int[] triangles, ClosureOptions options, double diagonal) =>
            new ContactSearch(neutral, triangles, options).Find(shape, diagonal);
    }
}
