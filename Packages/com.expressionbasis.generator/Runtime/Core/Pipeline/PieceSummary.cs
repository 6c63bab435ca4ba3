using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;
using ExpressionBasis.Solve;

namespace ExpressionBasis.Pipeline
{
    /// <summary>One connected piece of a mesh, for the log and the report.</summary>
    public sealed class PieceInfo
    {
        public int VertexCount;
        public int TriangleCount;
        /// <summary>Its vertices as ranges of indices, 0-based: "0–14061", "3–5, 9".</summary>
        public string Vertices;
        /// <summary>The OBJ materials (<c>usemtl</c>) and groups (<c>g</c>, <c>o</c>) of its faces, where the file has them.</summary>
        public List<string> Materials = new List<string>();
        public List<string> Groups = new List<string>();
        /// <summary>Source: transferred (some triangle of it is in M); target: matched (some
        /// triangle of it has a partner), else it has no counterpart.</summary>
        public bool InMap;
        internal List<int> VertexList = new List<int>();

        /// <summary>Materials and groups, for people: "M_Teeth" or "head (M_Face, M_BackHead)".</summary>
        public string Label
        {
            get
            {
                string m = string.Join(", ", Materials), g = string.Join(", ", Groups);
                if (g.Length == 0) return m;
                return m.Length == 0 ? g : $"{g} ({m})";
            }
        }
    }

    /// <summary>
    /// Which pieces of the source are transferred and which are left out (no marker touches them),
    /// and which pieces of the target have a counterpart and which do not, as M says — so it holds
    /// for a computed, cached or loaded correspondence alike. Pieces are connected components
    /// through all triangles, as the markers see them.
    /// </summary>
    public sealed class PieceSummary
    {
        public List<PieceInfo> Source { get; } = new List<PieceInfo>();
        public List<PieceInfo> Target { get; } = new List<PieceInfo>();

        public static PieceSummary Of(ObjMesh source, Vec3[] targetPositions, int[] targetTriangles, ObjMesh targetFile, TriangleMap map)
        {
            var r = new PieceSummary();
            var sourceUsed = new bool[source.TriangleCount];
            var targetUsed = new bool[targetTriangles.Length / 3];
            for (int p = 0; p < map.Count; p++)
            {
                if (!(map.Weight[p] > 0)) continue;
                sourceUsed[map.Source[p]] = true;
                targetUsed[map.Target[p]] = true;
            }
            r.Source.AddRange(Pieces(source.VertexCount, source.Triangles, source, sourceUsed));
            r.Target.AddRange(Pieces(targetPositions.Length, targetTriangles, targetFile, targetUsed));
            return r;
        }

        static List<PieceInfo> Pieces(int vertexCount, int[] triangles, ObjMesh file, bool[] used)
        {
            var piece = MeshAdjacency.Pieces(vertexCount, triangles, null, out int count);
            var list = new List<PieceInfo>(count);
            var vertices = new List<int>[count];
            var materials = new SortedSet<int>[count];
            var groups = new SortedSet<int>[count];
            for (int i = 0; i < count; i++)
            {
                list.Add(new PieceInfo());
                vertices[i] = new List<int>();
                materials[i] = new SortedSet<int>();
                groups[i] = new SortedSet<int>();
            }
            for (int v = 0; v < vertexCount; v++) if (piece[v] >= 0) vertices[piece[v]].Add(v);
            bool names = file != null && file.TriangleFace != null && file.TriangleCount == triangles.Length / 3;
            for (int t = 0; t < triangles.Length / 3; t++)
            {
                int k = piece[triangles[3 * t]];
                list[k].TriangleCount++;
                if (used[t]) list[k].InMap = true;
                if (!names) continue;
                int f = file.TriangleFace[t];
                if (file.FaceMaterial != null && f < file.FaceMaterial.Length && file.FaceMaterial[f] >= 0) materials[k].Add(file.FaceMaterial[f]);
                if (file.FaceGroup != null && f < file.FaceGroup.Length && file.FaceGroup[f] >= 0) groups[k].Add(file.FaceGroup[f]);
            }
            for (int i = 0; i < count; i++)
            {
                list[i].VertexCount = vertices[i].Count;
                list[i].VertexList = vertices[i];
                list[i].Vertices = Ranges(vertices[i]);
                if (names)
                {
                    list[i].Materials.AddRange(materials[i].Select(m => file.Materials[m]));
                    list[i].Groups.AddRange(groups[i].Select(g => file.Groups[g]));
                }
            }
            return list;
        }

        /// <summary>Sorted indices as ranges, the first few of them: "0–9408, 9500, 9600–9700, … (12 ranges)".</summary>
        public static string Ranges(IReadOnlyList<int> sorted, int most = 4)
        {
            var ranges = new List<string>();
            int total = 0;
            for (int i = 0; i < sorted.Count;)
            {
                int j = i;
                while (j + 1 < sorted.Count && sorted[j + 1] == sorted[j] + 1) j++;
                total++;
                if (ranges.Count < most)
                    ranges.Add(i == j ? sorted[i].ToString(CultureInfo.InvariantCulture)
                                      : FormattableString.Invariant($"{sorted[i]}–{sorted[j]}"));
                i = j + 1;
            }
            string s = string.Join(", ", ranges);
            return total > most ? $"{s}, … ({total} ranges)" : s;
        }

        /// <summary>"source pieces: transferred 1 (vertices 0–14061: M_Face, M_BackHead), left out 55 (…)".</summary>
        public string SourceLine() => Line("source pieces", Source, "transferred", "left out (no marker)");

        /// <summary>"target pieces: matched 1 (…), without a counterpart 55, held at the neutral (…)".</summary>
        public string TargetLine(UnmatchedPieceMotion motion) =>
            Line("target pieces", Target, "matched", motion == UnmatchedPieceMotion.Follow
                ? "without a counterpart, following the nearest transferred surface rigidly"
                : "without a counterpart, held at the neutral");

        static string Line(string what, List<PieceInfo> pieces, string inMap, string outOfMap)
        {
            var a = pieces.Where(p => p.InMap).ToList();
            var b = pieces.Where(p => !p.InMap).ToList();
            var s = new StringBuilder($"{what}: {inMap} {a.Count} ({Describe(a)})");
            if (b.Count > 0) s.Append($", {outOfMap} {b.Count} ({Describe(b)})");
            return s.ToString();
        }

        /// <summary>Pieces grouped by their names: "vertices 14062–17038: M_GumsTongue; 32 pieces, vertices 17039–21450: M_Teeth".</summary>
        static string Describe(List<PieceInfo> pieces)
        {
            if (pieces.Count == 0) return "none";
            var parts = new List<string>();
            foreach (var g in pieces.GroupBy(p => p.Label))
            {
                var list = g.ToList();
                string vertices = list.Count == 1 ? list[0].Vertices : RangesOf(list);
                string head = list.Count == 1 ? $"vertices {vertices}" : $"{list.Count} pieces, vertices {vertices}";
                parts.Add(g.Key.Length > 0 ? $"{head}: {g.Key}" : head);
            }
            return string.Join("; ", parts);
        }

        static string RangesOf(List<PieceInfo> pieces)
        {
            var all = pieces.SelectMany(p => p.VertexList).ToList();
            all.Sort();
            return Ranges(all);
        }

        /// <summary>A source piece this much smaller (by area) than another source piece marked onto
        /// the same target piece is taken for a tooth, an eyeball or a lash clicked onto skin.</summary>
        public const double SmallPieceShare = 0.1;

        /// <summary>
        /// One warning per target piece onto which markers put, besides a source piece, much smaller
        /// source pieces (under <see cref="SmallPieceShare"/> of its area): teeth, eyeballs or lashes
        /// clicked onto skin. The skin then takes their motion (the whole ICT head onto its face with
        /// its teeth and lashes marked onto the nearest skin: 12–26% mean error instead of 0.1%).
        /// </summary>
        public List<string> SmallPiecesOnSkin(ObjMesh source, int[] targetTriangles, int targetVertexCount, MarkerSet markers)
        {
            var warnings = new List<string>();
            if (markers == null) return warnings;
            var sourcePiece = MeshAdjacency.Pieces(source.VertexCount, source.Triangles, null, out int sourceCount);
            var targetPiece = MeshAdjacency.Pieces(targetVertexCount, targetTriangles, null, out _);
            var area = new double[sourceCount];
            for (int t = 0; t < source.TriangleCount; t++)
            {
                var a = source.Positions[source.Triangles[3 * t]];
                area[sourcePiece[source.Triangles[3 * t]]] += 0.5 * Vec3.Cross(source.Positions[source.Triangles[3 * t + 1]] - a, source.Positions[source.Triangles[3 * t + 2]] - a).Length;
            }
            var onto = new Dictionary<int, SortedDictionary<int, List<int>>>(); // target piece → source piece → pairs (1-based)
            for (int i = 0; i < markers.Pairs.Count; i++)
            {
                var m = markers.Pairs[i];
                if ((uint)m.Source >= (uint)source.VertexCount || (uint)m.Target >= (uint)targetVertexCount) continue;
                int sp = sourcePiece[m.Source], tp = targetPiece[m.Target];
                if (sp < 0 || tp < 0) continue;
                if (!onto.TryGetValue(tp, out var bySource)) onto[tp] = bySource = new SortedDictionary<int, List<int>>();
                if (!bySource.TryGetValue(sp, out var pairs)) bySource[sp] = pairs = new List<int>();
                pairs.Add(i + 1);
            }
            foreach (var kv in onto.OrderBy(kv => kv.Key))
            {
                int largest = kv.Value.Keys.OrderByDescending(k => area[k]).First();
                var small = kv.Value.Keys.Where(k => area[k] < SmallPieceShare * area[largest]).ToList();
                if (small.Count == 0) continue;
                var pairs = small.SelectMany(k => kv.Value[k]).OrderBy(p => p).ToList();
                string pairText = pairs.Count <= 6 ? string.Join(", ", pairs) : string.Join(", ", pairs.Take(5)) + $", … ({pairs.Count} pairs)";
                warnings.Add($"markers put {small.Count} small source piece{(small.Count == 1 ? "" : "s")} ({Describe(small.Select(k => Source[k]).ToList())}; pair{(pairs.Count == 1 ? "" : "s")} {pairText}) " +
                             $"onto the target piece (vertices {Target[kv.Key].Vertices}) that the source's (vertices {Source[largest].Vertices}) is marked onto: " +
                             "a tooth, an eyeball or a lash clicked onto skin gives the skin its motion; mark only the skin, or mark such a piece onto the target's own counterpart");
            }
            return warnings;
        }

        /// <summary>The report's "pieces": {"source": [...], "target": [...]}.</summary>
        public void Write(JsonWriter w, UnmatchedPieceMotion motion)
        {
            w.Name("pieces").BeginObject();
            w.Name("source").BeginArray();
            foreach (var p in Source) Piece(w, p).Property("transferred", p.InMap).EndObject();
            w.EndArray();
            w.Name("target").BeginArray();
            foreach (var p in Target)
                Piece(w, p).Property("matched", p.InMap)
                           .Property("motion", p.InMap ? "transferred" : motion == UnmatchedPieceMotion.Follow ? "follow" : "stay").EndObject();
            w.EndArray();
            w.EndObject();
        }

        static JsonWriter Piece(JsonWriter w, PieceInfo p)
        {
            w.BeginObject().Property("vertices", p.Vertices).Property("vertexCount", p.VertexCount).Property("triangles", p.TriangleCount);
            w.Name("materials").BeginArray();
            foreach (var m in p.Materials) w.String(m);
            w.EndArray();
            w.Name("groups").BeginArray();
            foreach (var g in p.Groups) w.String(g);
            w.EndArray();
            return w;
        }
    }
}
