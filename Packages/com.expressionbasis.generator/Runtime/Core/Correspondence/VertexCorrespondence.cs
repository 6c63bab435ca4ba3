using ExpressionBasis.Geometry;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// Where each target vertex sits on the source: a weighted set of source vertices (one with
    /// weight 1 for the same topology; a triangle's three with barycentric weights otherwise).
    /// Used for what gradients cannot give: whether a target vertex is one the expressions leave
    /// still (pinning), and the displacement of a piece's anchor.
    /// </summary>
    public sealed class VertexCorrespondence
    {
        /// <summary>Target vertex v samples entries Start[v] .. Start[v + 1] − 1.</summary>
        public int[] Start { get; }
        public int[] SourceVertex { get; }
        public double[] Weight { get; }
        public int TargetVertexCount => Start.Length - 1;

        public VertexCorrespondence(int[] start, int[] sourceVertex, double[] weight)
        {
            Start = start;
            SourceVertex = sourceVertex;
            Weight = weight;
        }

        public static VertexCorrespondence Identity(int n)
        {
            var start = new int[n + 1];
            var src = new int[n];
            var w = new double[n];
            for (int i = 0; i < n; i++) { start[i + 1] = i + 1; src[i] = i; w[i] = 1; }
            return new VertexCorrespondence(start, src, w);
        }

        /// <summary>The source quantity <paramref name="f"/> interpolated at target vertex v.</summary>
        public Vec3 Sample(int v, System.Func<int, Vec3> f)
        {
            Vec3 sum = Vec3.Zero;
            for (int e = Start[v]; e < Start[v + 1]; e++) sum += Weight[e] * f(SourceVertex[e]);
            return sum;
        }
    }
}
