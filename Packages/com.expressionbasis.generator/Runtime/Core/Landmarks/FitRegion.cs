using System.Threading.Tasks;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Landmarks
{
    /// <summary>
    /// The template triangles worth fitting once the pose is known: those with a corner within
    /// <c>radius</c> of the target surface. The rest (a whole head's back and neck over a face-only
    /// target) could never find a closest point within the solve's
    /// <see cref="CorrespondenceOptions.MaxDistance"/>, so they would only be carried along by
    /// smoothness; leaving them where the pose puts them keeps the landmarks' fit the same and
    /// makes the system, and each round's closest-point queries, as small as the overlap.
    /// </summary>
    public static class FitRegion
    {
        public static bool[] NearTarget(Vec3[] posed, int[] triangles, TriangleTree target, double radius)
        {
            var near = new bool[posed.Length];
            Parallel.For(0, posed.Length, new ParallelOptions { MaxDegreeOfParallelism = System.Environment.ProcessorCount },
                         v => near[v] = target.AnyWithin(posed[v], radius));
            var use = new bool[triangles.Length / 3];
            for (int t = 0; t < use.Length; t++)
                use[t] = near[triangles[3 * t]] || near[triangles[3 * t + 1]] || near[triangles[3 * t + 2]];
            return use;
        }
    }
}
