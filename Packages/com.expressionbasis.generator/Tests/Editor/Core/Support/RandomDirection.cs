using System;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Tests
{
    public static class RandomDirection
    {
        /// <summary>A unit vector, uniform over the sphere (rejection from the cube).</summary>
        public static Vec3 Next(Random random)
        {
            while (true)
            {
                var v = new Vec3(2 * random.NextDouble() - 1, 2 * random.NextDouble() - 1, 2 * random.NextDouble() - 1);
                if (v.LengthSquared > 1e-6 && v.LengthSquared <= 1) return v.Normalized();
            }
        }
    }
}
