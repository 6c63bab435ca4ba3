using System;
using System.Collections.Generic;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// How far M reaches on the target, and what the transfer does where it does not.
    /// <list type="bullet">
    /// <item>A target triangle's cover is its largest pair weight in M (at most 1): 1 where the
    /// template reaches, falling over the border rings (<see cref="TriangleMapBuilder"/>), 0
    /// beyond. The rest of its term goes to the identity gradient, ‖T_t − I‖², which keeps the
    /// triangle as in the neutral (its minimiser is the neutral's own edges, W̃ = W); summed by
    /// area it is the Dirichlet energy of the displacement, so the uncovered surface moves as a
    /// membrane: as little as it can while it stays attached to what the template moves. Its
    /// weight is <see cref="MembraneWeight"/> × (1 − cover) × area, light, so that the parts the
    /// template lacks follow it and do not hold it back (a whole head's mouth socket, behind lips
    /// that open; its neck under a chin that drops). It is the same kind of 3×3 block as a pair's,
    /// so the matrix stays independent of the expression and one factorization serves every shape.</item>
    /// <item>A vertex of a piece the template reaches that lies farther than the hold distance
    /// from every fully covered triangle is held at the neutral (<see cref="FixedKind.Uncovered"/>):
    /// the membrane fades to it, and nothing farther away moves at all.</item>
    /// <item>A target piece (connected component) without any pair has no counterpart on the
    /// source (its own teeth, eyeballs, lashes, hair cards, clothes): every vertex of it is held
    /// (<see cref="FixedKind.Unmatched"/>), at the neutral or moved rigidly
    /// (<see cref="UnmatchedPieceMotion.Follow"/>).</item>
    /// </list>
    /// With the same topology (M the identity) every triangle is covered and nothing changes.
    /// </summary>
    public sealed class TargetCoverage
    {
        /// <summary>Per target triangle, in [0, 1].</summary>
        public double[] Cover { get; }
        /// <summary>Per target triangle: the identity term's weight (0 for most).</summary>
        public double[] IdentityWeight { get; }
        /// <summary>Per target vertex: <see cref="FixedKind.Uncovered"/>, <see cref="FixedKind.Unmatched"/>
        /// or <see cref="FixedKind.Free"/> (for <see cref="FixedVertices.Plan"/>).</summary>
        public FixedKind[] Held { get; }
        /// <summary>The vertices of each target piece without a counterpart.</summary>
        public List<int[]> UnmatchedPieces { get; } = new List<int[]>();
        /// <summary>Per target vertex: on a fully covered triangle (where an anchor belongs).</summary>
        public bool[] Covered { get; private set; }
        public int IdentityTriangleCount { get; }

        /// <summary>The identity term's weight relative to a pair's (by area): light, so that the
        /// face moves as the template says. The ICT face onto the whole ICT head (its mouth socket
        /// behind the lips, its scalp and neck): mean error in jawOpen 0.21% of the largest
        /// displacement at 1e-4, 0.33% at 1e-3, 2.7% at 1e-2, 9% at 1 (lips held by the socket);
        /// onto the face alone 0.20%. The membrane's own shape does not depend on the weight
        /// (it is the least-strain surface between what the template moves and what is held), only
        /// how much it pulls back.</summary>
        public const double MembraneWeight = 0.0001;

        TargetCoverage(double[] cover, double[] identity, FixedKind[] held, int identityCount)
        {
            Cover = cover;
            IdentityWeight = identity;
            Held = held;
            IdentityTriangleCount = identityCount;
        }

        /// <summary><paramref name="holdDistance"/>: vertices farther than this from every fully
        /// covered triangle are held (in the target's units).</summary>
        public static TargetCoverage Of(TriangleMap map, Vec3[] target, int[] triangles, bool[] valid, double holdDistance)
        {
            int n = target.Length, m = triangles.Length / 3;
            var cover = new double[m];
            var identity = new double[m];
            var held = new FixedKind[n];
            if (map.IsIdentity)
            {
                for (int t = 0; t < m; t++) cover[t] = 1;
                return new TargetCoverage(cover, identity, held, 0) { Covered = null };
            }
            for (int p = 0; p < map.Count; p++)
            {
                double w = Math.Min(1, map.Weight[p]);
                if (w > cover[map.Target[p]]) cover[map.Target[p]] = w;
            }
            var piece = MeshAdjacency.Pieces(n, triangles, null, out int pieces);
            var matched = new bool[pieces];
            var touchesCover = new bool[n];
            var touchesValid = new bool[n];
            for (int t = 0; t < m; t++)
            {
                int r = piece[triangles[3 * t]];
                if (cover[t] > 0) matched[r] = true;
                for (int k = 0; k < 3; k++)
                {
                    int v = triangles[3 * t + k];
                    if (cover[t] > 0) touchesCover[v] = true;
                    if (valid[t]) touchesValid[v] = true;
                }
            }
            // The surface the template covers, to measure how far an uncovered vertex lies from it.
            var full = new bool[m];
            bool anyFull = false;
            for (int t = 0; t < m; t++) anyFull |= full[t] = valid[t] && cover[t] >= 1;
            if (!anyFull) for (int t = 0; t < m; t++) full[t] = valid[t] && cover[t] > 0;
            TriangleTree covered = null;
            var unmatched = new List<int>[pieces];
            for (int v = 0; v < n; v++)
            {
                int r = piece[v];
                if (r < 0) continue; // in no face: isolated, as before
                if (!matched[r])
                {
                    held[v] = FixedKind.Unmatched;
                    (unmatched[r] ??= new List<int>()).Add(v);
                    continue;
                }
                if (touchesCover[v] || !touchesValid[v]) continue;
                covered ??= new TriangleTree(target, triangles, full);
                if (!covered.Closest(target[v], Vec3.Zero, holdDistance).Found) held[v] = FixedKind.Uncovered;
            }
            int count = 0;
            for (int t = 0; t < m; t++)
            {
                if (!valid[t] || cover[t] >= 1 || !matched[piece[triangles[3 * t]]]) continue;
                int a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
                if (held[a] != FixedKind.Free && held[b] != FixedKind.Free && held[c] != FixedKind.Free) continue; // nothing to solve
                identity[t] = MembraneWeight * (1 - cover[t]) * 0.5 * Vec3.Cross(target[b] - target[a], target[c] - target[a]).Length;
                if (identity[t] > 0) count++;
            }
            var onFull = new bool[n];
            for (int t = 0; t < m; t++)
                if (full[t]) for (int k = 0; k < 3; k++) onFull[triangles[3 * t + k]] = true;
            var result = new TargetCoverage(cover, identity, held, count) { Covered = onFull };
            foreach (var list in unmatched) if (list != null) result.UnmatchedPieces.Add(list.ToArray());
            return result;
        }
    }
}
