namespace ExpressionBasis.Geometry
{
    /// <summary>The point of a triangle nearest to a query point, with its barycentric
    /// coordinates (Ericson, Real-Time Collision Detection, §5.1.5): inside the triangle, on an
    /// edge, or at a corner — never just the nearest vertex.</summary>
    public static class ClosestPointOnTriangle
    {
        public static Vec3 Find(Vec3 p, Vec3 a, Vec3 b, Vec3 c, out double u, out double v, out double w)
        {
            var ab = b - a;
            var ac = c - a;
            var ap = p - a;
            double d1 = Vec3.Dot(ab, ap), d2 = Vec3.Dot(ac, ap);
            if (d1 <= 0 && d2 <= 0) { u = 1; v = 0; w = 0; return a; }
            var bp = p - b;
            double d3 = Vec3.Dot(ab, bp), d4 = Vec3.Dot(ac, bp);
            if (d3 >= 0 && d4 <= d3) { u = 0; v = 1; w = 0; return b; }
            double vc = d1 * d4 - d3 * d2;
            if (vc <= 0 && d1 >= 0 && d3 <= 0)
            {
                double t = d1 / (d1 - d3);
                u = 1 - t; v = t; w = 0;
                return a + t * ab;
            }
            var cp = p - c;
            double d5 = Vec3.Dot(ab, cp), d6 = Vec3.Dot(ac, cp);
            if (d6 >= 0 && d5 <= d6) { u = 0; v = 0; w = 1; return c; }
            double vb = d5 * d2 - d1 * d6;
            if (vb <= 0 && d2 >= 0 && d6 <= 0)
            {
                double t = d2 / (d2 - d6);
                u = 1 - t; v = 0; w = t;
                return a + t * ac;
            }
            double va = d3 * d6 - d5 * d4;
            if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
            {
                double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
                u = 0; v = 1 - t; w = t;
                return b + t * (c - b);
            }
            double denom = va + vb + vc;
            if (!(denom > 0)) { u = 1; v = 0; w = 0; return a; } // degenerate triangle
            double sv = vb / denom, sw = vc / denom;
            u = 1 - sv - sw; v = sv; w = sw;
            return a + sv * ab + sw * ac;
        }
    }
}
