using System;
using System.Collections.Generic;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Equation (6): M = {(S₁, T₁), …}: target triangle Tᵢ should deform like source triangle Sᵢ.
    /// Many-to-many in general; the identity when source and target share a topology. A pair may
    /// carry a weight (1 for the paper's plain sum). A weight below 1 is a partial cover: the
    /// border rings of the template's reach (<see cref="TriangleMapBuilder"/>), where the transfer
    /// gives the rest of the triangle's term, 1 − its largest pair weight, to the identity; a
    /// target triangle without a pair keeps the identity altogether.
    /// </summary>
    public sealed class TriangleMap
    {
        public int[] Source { get; }
        public int[] Target { get; }
        public double[] Weight { get; }
        public int SourceTriangleCount { get; }
        public int TargetTriangleCount { get; }
        public int Count => Source.Length;
        /// <summary>True when this is the same-topology identity map.</summary>
        public bool IsIdentity { get; }

        public TriangleMap(int[] source, int[] target, double[] weight, int sourceTriangleCount, int targetTriangleCount, bool isIdentity = false)
        {
            if (source.Length != target.Length || (weight != null && weight.Length != source.Length))
                throw new ArgumentException("map arrays differ in length");
            for (int i = 0; i < source.Length; i++)
            {
                if ((uint)source[i] >= (uint)sourceTriangleCount || (uint)target[i] >= (uint)targetTriangleCount)
                    throw new ArgumentException($"map pair {i} ({source[i]}, {target[i]}) is out of range for {sourceTriangleCount} source and {targetTriangleCount} target triangles");
                if (weight != null && !(weight[i] >= 0 && weight[i] < double.PositiveInfinity))
                    throw new ArgumentException($"map pair {i} has weight {weight[i]}; weights must be finite and non-negative");
            }
            Source = source;
            Target = target;
            Weight = weight ?? Fill(source.Length, 1.0);
            SourceTriangleCount = sourceTriangleCount;
            TargetTriangleCount = targetTriangleCount;
            IsIdentity = isIdentity;
        }

        public static TriangleMap Identity(int triangleCount)
        {
            var idx = new int[triangleCount];
            for (int i = 0; i < idx.Length; i++) idx[i] = i;
            return new TriangleMap(idx, (int[])idx.Clone(), null, triangleCount, triangleCount, true);
        }

        static double[] Fill(int n, double v)
        {
            var a = new double[n];
            for (int i = 0; i < n; i++) a[i] = v;
            return a;
        }

        /// <summary>Target triangles that no pair covers.</summary>
        public List<int> UncoveredTargets()
        {
            var covered = new bool[TargetTriangleCount];
            foreach (var t in Target) covered[t] = true;
            var list = new List<int>();
            for (int t = 0; t < covered.Length; t++) if (!covered[t]) list.Add(t);
            return list;
        }
    }
}
