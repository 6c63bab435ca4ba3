using System;
using System.IO;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Samples
{
    /// <summary>The benchmark's target: the ICT generic neutral plus a seeded mix of its identity
    /// modes, neutral + Σ wᵢ (identityᵢ − neutral), wᵢ ~ N(0, 1).</summary>
    public static class IctTarget
    {
        public const int Seed = 20261213;

        public static double[] Weights(int count, int seed = Seed)
        {
            var random = new Random(seed);
            var w = new double[count];
            for (int i = 0; i < count; i++)
            {
                // Box–Muller: System.Random gives uniforms only.
                double u1 = 1.0 - random.NextDouble(), u2 = random.NextDouble();
                w[i] = Math.Sqrt(-2 * Math.Log(u1)) * Math.Cos(2 * Math.PI * u2);
            }
            return w;
        }

        public static ObjMesh Build(string ictFolder, int identities = 10, int seed = Seed)
        {
            var neutral = ObjMesh.Read(Path.Combine(ictFolder, "generic_neutral_mesh.obj"));
            var p = (Vec3[])neutral.Positions.Clone();
            var w = Weights(identities, seed);
            for (int i = 0; i < identities; i++)
            {
                var id = ObjMesh.Read(Path.Combine(ictFolder, $"identity{i:000}.obj"), keepLayout: false);
                for (int v = 0; v < p.Length; v++) p[v] += w[i] * (id.Positions[v] - neutral.Positions[v]);
            }
            return neutral.WithPositions(p);
        }
    }
}
