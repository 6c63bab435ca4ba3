using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// How well the target is mirror-symmetric about the template's left/right plane carried by a
    /// candidate pose: a face is, so of two poses that fit about equally, the right one puts the
    /// plane where the target's own symmetry is. The template's plane comes from its landmarks'
    /// left/right pairs (<see cref="LandmarkSet.Counterparts"/>).
    /// </summary>
    public sealed class SymmetryScore
    {
        readonly Vec3 _point, _normal;
        public bool Available { get; }

        public SymmetryScore(Vec3[] source, LandmarkSet landmarks)
        {
            var counterpart = landmarks.Counterparts();
            Vec3 direction = Vec3.Zero, mid = Vec3.Zero;
            int pairs = 0;
            for (int i = 0; i < counterpart.Length; i++)
            {
                int j = counterpart[i];
                if (j <= i) continue;
                var a = source[landmarks.Landmarks[i].Vertex];
                var b = source[landmarks.Landmarks[j].Vertex];
                var d = a - b;
                // One orientation for every pair: the name decides which is L (either sign is a plane normal).
                direction += System.Array.IndexOf(landmarks.Landmarks[i].Name.Split('_'), "L") >= 0 ? d : -d;
                mid += 0.5 * (a + b);
                pairs++;
            }
            Available = pairs > 0 && direction.LengthSquared > 0;
            if (!Available) return;
            _normal = direction.Normalized();
            _point = mid / pairs;
        }

        /// <summary>Median distance from the mirrored target points to the target surface ÷ the
        /// scaled template's diagonal (0 for a perfectly symmetric target); +∞ when unavailable.</summary>
        public double Of(SimilarityTransform pose, IReadOnlyList<Vec3> samples, double sampleDiagonal, TriangleTree target)
        {
            if (!Available) return double.PositiveInfinity;
            var n = (pose.Rotation * _normal).Normalized();
            var c = pose.Apply(_point);
            var d = new double[samples.Count];
            for (int i = 0; i < samples.Count; i++)
            {
                var q = target.Closest(pose.Apply(samples[i]), Vec3.Zero).Point;
                var mirrored = q - 2 * Vec3.Dot(q - c, n) * n;
                d[i] = target.Closest(mirrored, Vec3.Zero).Distance;
            }
            return ScaledIcp.Median(d) / (pose.Scale * sampleDiagonal);
        }
    }
}
