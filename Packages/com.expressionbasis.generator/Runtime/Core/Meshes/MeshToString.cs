using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// Writes a mesh as OBJ text: the template's file with new positions. Faces (quads stay
    /// quads), UVs, groups, materials and comments come back as they were; normals are recomputed
    /// from the new positions if the template had them. Numbers print with the invariant culture
    /// in their shortest round-trip form, so parse → write → parse gives back the same doubles.
    /// Every line ends in LF, whatever the template's line ends were (LF, CRLF or a lone CR).
    /// </summary>
    public static class MeshToString
    {
        public static string Write(ObjMesh template, IReadOnlyList<Vec3> positions)
        {
            var sw = new System.IO.StringWriter(new StringBuilder(48 * (template.VertexCount + template.FaceCount + template.TexCoords.Length / 2) + 1024),
                                                CultureInfo.InvariantCulture);
            Write(sw, template, positions);
            return sw.ToString();
        }

        /// <summary>Streams the OBJ text to <paramref name="writer"/> (a file needs no whole-file string).</summary>
        public static void Write(System.IO.TextWriter writer, ObjMesh template, IReadOnlyList<Vec3> positions)
        {
            if (positions.Count != template.VertexCount)
                throw new ArgumentException($"{positions.Count} positions for a mesh of {template.VertexCount} vertices");
            for (int i = 0; i < positions.Count; i++)
                if (!positions[i].IsFinite)
                    throw new ArgumentException($"vertex {i} is {positions[i]}: an OBJ never gets a non-finite position");
            var normals = template.Normals.Length > 0 ? RecomputeNormals(template, positions) : template.Normals;
            var sb = new StringBuilder(1 << 16);
            var buffer = new char[64];
            var block = new char[1 << 16];
            void Flush(bool force)
            {
                if (!force && sb.Length < 60000) return;
                for (int start = 0; start < sb.Length; start += block.Length)
                {
                    int count = Math.Min(block.Length, sb.Length - start);
                    sb.CopyTo(start, block, 0, count);
                    writer.Write(block, 0, count);
                }
                sb.Clear();
            }
            if (template.Layout != null)
            {
                foreach (var line in template.Layout)
                {
                    switch (line.Kind)
                    {
                        case ObjLineKind.Position:
                            AppendVector(sb, "v ", positions[line.Index], buffer);
                            if (line.Text != null) sb.Append(' ').Append(line.Text);
                            break;
                        case ObjLineKind.Normal:
                            AppendVector(sb, "vn ", normals[line.Index], buffer);
                            break;
                        default:
                            sb.Append(line.Text);
                            break;
                    }
                    sb.Append('\n');
                    Flush(false);
                }
            }
            else WriteCanonical(sb, template, positions, normals, buffer);
            Flush(true);
        }

        /// <summary>Writes a mesh that has no original file layout (one built in code).</summary>
        static void WriteCanonical(StringBuilder sb, ObjMesh m, IReadOnlyList<Vec3> positions, Vec3[] normals, char[] buffer)
        {
            for (int i = 0; i < positions.Count; i++) { AppendVector(sb, "v ", positions[i], buffer); sb.Append('\n'); }
            for (int i = 0; i + 1 < m.TexCoords.Length; i += 2)
            {
                sb.Append("vt ");
                AppendNumber(sb, m.TexCoords[i], buffer);
                sb.Append(' ');
                AppendNumber(sb, m.TexCoords[i + 1], buffer);
                sb.Append('\n');
            }
            foreach (var n in normals) { AppendVector(sb, "vn ", n, buffer); sb.Append('\n'); }
            int material = -1;
            for (int f = 0; f < m.FaceCount; f++)
            {
                if (m.FaceMaterial[f] != material && m.FaceMaterial[f] >= 0)
                {
                    material = m.FaceMaterial[f];
                    sb.Append("usemtl ").Append(m.Materials[material]).Append('\n');
                }
                sb.Append('f');
                for (int c = m.FaceStart[f]; c < m.FaceStart[f + 1]; c++)
                {
                    sb.Append(' ').Append(m.CornerPosition[c] + 1);
                    bool t = m.CornerTexCoord[c] >= 0, n = m.CornerNormal[c] >= 0;
                    if (t || n) sb.Append('/');
                    if (t) sb.Append(m.CornerTexCoord[c] + 1);
                    if (n) sb.Append('/').Append(m.CornerNormal[c] + 1);
                }
                sb.Append('\n');
            }
        }

        /// <summary>
        /// Each normal index becomes the normalised sum of the (area-weighted) normals of the face
        /// corners that use it. Hard edges and smoothing stay as the artist authored them, because
        /// the grouping of corners into shared normals is the template's.
        /// </summary>
        public static Vec3[] RecomputeNormals(ObjMesh m, IReadOnlyList<Vec3> positions)
        {
            var sum = new Vec3[m.Normals.Length];
            for (int f = 0; f < m.FaceCount; f++)
            {
                var n = PolygonNormal(m, f, positions);
                for (int c = m.FaceStart[f]; c < m.FaceStart[f + 1]; c++)
                    if (m.CornerNormal[c] >= 0) sum[m.CornerNormal[c]] += n;
            }
            for (int i = 0; i < sum.Length; i++)
                sum[i] = NormalizeOr(sum[i], m.Normals[i]);
            return sum;
        }

        /// <summary>The unit vector along <paramref name="v"/>, also where its squared length over-
        /// or underflows (coordinates beyond about 1e154 or below 1e-154); <paramref name="fallback"/>
        /// (the template's normal) where v has no direction: zero, infinite or NaN. So the writer
        /// never prints a normal that its own reader refuses.</summary>
        static Vec3 NormalizeOr(Vec3 v, Vec3 fallback)
        {
            double l2 = v.LengthSquared;
            if (l2 > 0 && !double.IsInfinity(l2)) return v.Normalized();
            double max = Math.Max(Math.Abs(v.X), Math.Max(Math.Abs(v.Y), Math.Abs(v.Z)));
            if (max > 0 && !double.IsInfinity(max)) return (v / max).Normalized();
            return fallback;
        }

        /// <summary>Newell's normal: twice the area vector of a (possibly non-planar) polygon.</summary>
        static Vec3 PolygonNormal(ObjMesh m, int f, IReadOnlyList<Vec3> p)
        {
            Vec3 n = Vec3.Zero;
            int a = m.FaceStart[f], e = m.FaceStart[f + 1];
            var o = p[m.CornerPosition[a]];
            for (int c = a + 1; c + 1 < e; c++)
                n += Vec3.Cross(p[m.CornerPosition[c]] - o, p[m.CornerPosition[c + 1]] - o);
            return n;
        }

        static void AppendVector(StringBuilder sb, string keyword, Vec3 v, char[] buffer)
        {
            sb.Append(keyword);
            AppendNumber(sb, v.X, buffer);
            sb.Append(' ');
            AppendNumber(sb, v.Y, buffer);
            sb.Append(' ');
            AppendNumber(sb, v.Z, buffer);
        }

        /// <summary>Shortest round-trip form (.NET's "R"), invariant culture: '.' decimals under any
        /// locale; <see cref="RoundTripNumber"/> (the byte writer's formatter too). Needs a buffer of
        /// at least <see cref="RoundTripNumber.MaxLength"/> chars.</summary>
        public static void AppendNumber(StringBuilder sb, double value, char[] buffer)
        {
            int written = RoundTripNumber.Format(buffer, 0, value);
            sb.Append(buffer, 0, written);
        }

        public static string FormatNumber(double value)
        {
            var buffer = new char[RoundTripNumber.MaxLength];
            return new string(buffer, 0, RoundTripNumber.Format(buffer, 0, value));
        }
    }
}
