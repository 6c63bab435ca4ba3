using System;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>Where one landmark lands on the target, and how sure that is.</summary>
    public readonly struct LandmarkTarget
    {
        public readonly int Vertex;
        /// <summary>Distance from the fitted landmark to the chosen vertex ÷ the target's diagonal.</summary>
        public readonly double FitDistance;
        /// <summary>Distance from the fitted landmark to the nearest surface facing the other way
        /// (the other lip, the other eyelid) ÷ the target's diagonal: small where two surfaces lie close.</summary>
        public readonly double Gap;
        public readonly double Confidence;

        public LandmarkTarget(int vertex, double fitDistance, double gap)
        {
            Vertex = vertex;
            FitDistance = fitDistance;
            Gap = gap;
            Confidence = LandmarkTargets.Confidence(fitDistance, gap);
        }
    }

    /// <summary>
    /// A fitted landmark's target vertex: the nearest vertex of the nearest target triangle that
    /// faces the same way as the fitted template there. Where two surfaces lie close (lips 0.2 mm
    /// apart, closed eyelids) the nearest vertex overall may be on the wrong one; the normal
    /// decides the side.
    /// </summary>
    public sealed class LandmarkTargets
    {
        /// <summary>Fit distance (÷ diagonal) at which the confidence halves.</summary>
        public const double FitScale = 0.005;
        /// <summary>Gap to an opposite surface (÷ diagonal) at which the confidence halves.</summary>
        public const double GapScale = 0.002;

        readonly Vec3[] _target;
        readonly int[] _triangles;
        readonly TriangleTree _tree;
        readonly double _diagonal;

        public LandmarkTargets(Vec3[] target, int[] triangles, TriangleTree tree)
        {
            _target = target;
            _triangles = triangles;
            _tree = tree;
            _diagonal = Math.Max(Bounds.Diagonal(target), double.Epsilon);
        }

        /// <summary>The target vertex for a landmark fitted at <paramref name="point"/> with the template's normal
        /// <paramref name="normal"/> there, on the target pieces <paramref name="allowed"/> (by
        /// <paramref name="trianglePiece"/>; null: any), so that an eyelid landmark does not land on an eyeball or a lash.</summary>
        public LandmarkTarget Find(Vec3 point, Vec3 normal, int[] trianglePiece, bool[] allowed)
        {
            var hit = _tree.Closest(point, normal, double.PositiveInfinity, trianglePiece, allowed);
            if (!hit.Found) hit = _tree.Closest(point, Vec3.Zero, double.PositiveInfinity, trianglePiece, allowed); // no triangle faces that way
            if (!hit.Found) hit = _tree.Closest(point, Vec3.Zero);
            int best = -1;
            double bestDistance = double.PositiveInfinity;
            for (int k = 0; k < 3; k++)
            {
                int v = _triangles[3 * hit.Triangle + k];
                double d = (_target[v] - point).Length;
                if (d < bestDistance) { bestDistance = d; best = v; }
            }
            double gap = normal.LengthSquared > 0 ? _tree.Closest(point, -normal).Distance : double.PositiveInfinity;
            return new LandmarkTarget(best, bestDistance / _diagonal, gap / _diagonal);
        }

        /// <summary>Confidence in [0, 1]: 1 / (1 + fit / <see cref="FitScale"/>) × gap / (gap + <see cref="GapScale"/>):
        /// low where the fitted template is far from the target, or where another surface facing the other way is close.</summary>
        public static double Confidence(double fitDistance, double gap)
        {
            double fit = 1 / (1 + fitDistance / FitScale);
            double side = double.IsPositiveInfinity(gap) ? 1 : gap / (gap + GapScale);
            return fit * side;
        }
    }
}
