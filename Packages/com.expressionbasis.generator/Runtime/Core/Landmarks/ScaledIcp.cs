using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// Iterative closest points with scale: from a starting similarity, each round pairs every
    /// template sample with the closest target surface point whose normal faces the same way,
    /// drops the pairs beyond <see cref="TrimFactor"/> × the median distance (parts one mesh has
    /// and the other lacks) and refits the similarity to the rest (<see cref="SimilarityTransform.Fit"/>).
    /// </summary>
    public static class ScaledIcp
    {
        public const double TrimFactor = 2.5;
        static readonly System.Threading.Tasks.ParallelOptions Parallel = new System.Threading.Tasks.ParallelOptions { MaxDegreeOfParallelism = Environment.ProcessorCount };

        public sealed class Result
        {
            public SimilarityTransform Transform { get; set; }
            /// <summary>Median sample-to-surface distance ÷ the scaled template's diagonal: the
            /// robust residual, independent of either mesh's unit.</summary>
            public double Residual { get; set; }
            public int Rounds { get; set; }
        }

        /// <summary>ICP from <paramref name="start"/> for at most <paramref name="rounds"/> refits. The residual is
        /// that of the final transform (one more pass of queries after the last refit) unless
        /// <paramref name="finalResidual"/> is false: then it is the last pass's, before the last refit,
        /// for a caller that keeps only the transform (the pass is 1 in rounds + 1 of the queries).
        /// <paramref name="parallel"/> false runs the queries on the calling thread, for a caller that
        /// already runs several registrations side by side. <paramref name="hints"/>, where given (one per
        /// sample, −1 for none), are the triangles the samples' first queries start from (see
        /// <see cref="TriangleTree.Closest(Vec3, Vec3, int)"/>), and are left holding the last ones
        /// found, for a registration that goes on from this one.</summary>
        public static Result Run(IReadOnlyList<Vec3> samples, IReadOnlyList<Vec3> normals, double sampleDiagonal, TriangleTree target,
                                 SimilarityTransform start, int rounds, bool finalResidual = true, bool parallel = true, int[] hints = null)
        {
            var transform = start;
            int n = samples.Count;
            var distance = new double[n];
            var closest = new Vec3[n];
            var found = new bool[n];
            // Each sample's triangle of the last round: the next round's search starts from it (a
            // transform that moved little leaves most samples on or next to it).
            if (hints != null && hints.Length != n) throw new ArgumentException("one hint per sample", nameof(hints));
            var last = hints ?? new int[n];
            if (hints == null) for (int i = 0; i < n; i++) last[i] = -1;
            double residual = double.PositiveInfinity;
            int done = 0;
            for (int round = 0; round <= rounds; round++)
            {
                var current = transform;
                void Query(int i)
                {
                    var hit = target.Closest(current.Apply(samples[i]), current.Rotation * normals[i], last[i]);
                    found[i] = hit.Found;
                    last[i] = hit.Triangle;
                    closest[i] = hit.Point;
                    distance[i] = hit.Found ? hit.Distance : double.PositiveInfinity;
                }
                // The queries in parallel (each writes only its own sample); the pose search runs several of these at once too.
                if (parallel) System.Threading.Tasks.Parallel.For(0, n, Parallel, Query);
                else for (int i = 0; i < n; i++) Query(i);
                double median = Median(distance);
                residual = median / (transform.Scale * sampleDiagonal);
                if (round == rounds || !(median < double.PositiveInfinity)) break;
                var from = new List<Vec3>(n);
                var to = new List<Vec3>(n);
                double cut = Math.Max(TrimFactor * median, 1e-12 * transform.Scale * sampleDiagonal);
                for (int i = 0; i < n; i++)
                    if (found[i] && distance[i] <= cut) { from.Add(samples[i]); to.Add(closest[i]); }
                if (from.Count < 4) break;
                var next = SimilarityTransform.Fit(from, to);
                if (!(next.Scale > 0) || !next.Translation.IsFinite) break;
                double moved = 0;
                for (int i = 0; i < n; i += Math.Max(1, n / 64)) moved = Math.Max(moved, (next.Apply(samples[i]) - transform.Apply(samples[i])).Length);
                transform = next;
                done = round + 1;
                if (!finalResidual && done == rounds) break; // the last refit: no pass of queries after it
                if (moved < 1e-5 * transform.Scale * sampleDiagonal) break;
            }
            return new Result { Transform = transform, Residual = residual, Rounds = done };
        }

        public static double Median(double[] values)
        {
            var sorted = (double[])values.Clone();
            Array.Sort(sorted);
            return sorted.Length == 0 ? double.PositiveInfinity : sorted[sorted.Length / 2];
        }
    }
}
