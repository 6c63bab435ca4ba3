using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>1-to-4 midpoint subdivision of a triangle mesh: the original vertices first (same
    /// indices), then one vertex per edge. Knows its own exact M and vertex correspondence.</summary>
    public sealed class MidpointSubdivision
    {
        public int[] Triangles { get; }
        public int[] Parent { get; }
        /// <summary>Edge midpoint vertex k (k ≥ original count) lies between EdgeA[k − n] and EdgeB[k − n].</summary>
        public List<int> EdgeA { get; } = new List<int>();
        public List<int> EdgeB { get; } = new List<int>();
        public int OriginalCount { get; }
        public int VertexCount => OriginalCount + EdgeA.Count;

        public MidpointSubdivision(int vertexCount, int[] triangles)
        {
            OriginalCount = vertexCount;
            var mid = new Dictionary<long, int>(new MixedKey());
            int Mid(int a, int b)
            {
                long key = a < b ? ((long)a << 32) | (uint)b : ((long)b << 32) | (uint)a;
                if (!mid.TryGetValue(key, out int m))
                {
                    m = vertexCount + EdgeA.Count;
                    mid[key] = m;
                    EdgeA.Add(a);
                    EdgeB.Add(b);
                }
                return m;
            }
            int count = triangles.Length / 3;
            Triangles = new int[12 * count];
            Parent = new int[4 * count];
            for (int t = 0; t < count; t++)
            {
                int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
                int ab = Mid(a, b), bc = Mid(b, c), ca = Mid(c, a);
                var children = new[] { a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca };
                for (int k = 0; k < 12; k++) Triangles[12 * t + k] = children[k];
                for (int k = 0; k < 4; k++) Parent[4 * t + k] = t;
            }
        }

        /// <summary>Edge keys a &lt;&lt; 32 | b hashed with their bits mixed: long's own hash is
        /// a ^ b, which collides wholesale for a mesh's neighbouring indices (minutes to subdivide
        /// the ICT head twice).</summary>
        sealed class MixedKey : IEqualityComparer<long>
        {
            public bool Equals(long x, long y) => x == y;
            public int GetHashCode(long key) => (int)(unchecked((ulong)key * 0x9E3779B97F4A7C15UL) >> 32);
        }

        public Vec3[] Apply(Vec3[] p)
        {
            var r = new Vec3[VertexCount];
            for (int i = 0; i < OriginalCount; i++) r[i] = p[i];
            for (int k = 0; k < EdgeA.Count; k++) r[OriginalCount + k] = 0.5 * (p[EdgeA[k]] + p[EdgeB[k]]);
            return r;
        }

        public TriangleMap Map(int sourceTriangles)
        {
            var target = new int[Parent.Length];
            for (int i = 0; i < target.Length; i++) target[i] = i;
            return new TriangleMap((int[])Parent.Clone(), target, null, sourceTriangles, Parent.Length);
        }

        public VertexCorrespondence Vertices()
        {
            var start = new List<int> { 0 };
            var src = new List<int>();
            var w = new List<double>();
            for (int i = 0; i < OriginalCount; i++) { src.Add(i); w.Add(1); start.Add(src.Count); }
            for (int k = 0; k < EdgeA.Count; k++) { src.Add(EdgeA[k]); w.Add(0.5); src.Add(EdgeB[k]); w.Add(0.5); start.Add(src.Count); }
            return new VertexCorrespondence(start.ToArray(), src.ToArray(), w.ToArray());
        }
    }
}
