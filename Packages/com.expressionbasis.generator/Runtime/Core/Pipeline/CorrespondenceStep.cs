using System;
using System.IO;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Pipeline
{
    /// <summary>The correspondence from markers with its progress, in one place for
    /// <c>generate</c>, <c>correspond</c>, the Unity window and batch mode: each round is a log
    /// line (energies and fit) and a progress fraction.</summary>
    public static class CorrespondenceStep
    {
        /// <summary>
        /// Before any deformation (and before the correspondence cache is consulted): validates the
        /// markers against both meshes, then fits the similarity from them and measures each pair's
        /// residual against the target's bounding-box diagonal (<see cref="MarkerCheck"/>). Markers
        /// above <see cref="MarkerCheck.RefuseRms"/> stop here with a <see cref="MarkerException"/>
        /// (exit 3) unless <paramref name="acceptMarkers"/>; the returned check's
        /// <see cref="MarkerCheck.Warnings"/> are the caller's to pass on (GenerateResult.Warnings).
        /// </summary>
        public static MarkerCheck CheckMarkers(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                               MarkerSet markers, string markersName, bool acceptMarkers, TextWriter log)
        {
            log ??= TextWriter.Null;
            MeshCorrespondence.Validate(source, sourceTriangles, target, targetTriangles, markers, markersName);
            var check = MarkerCheck.Run(source, target, markers, markersName);
            int worst = check.Worst[0];
            string name = markers.Pairs[worst].Name != null ? $" (\"{markers.Pairs[worst].Name}\")" : "";
            log.WriteLine(FormattableString.Invariant(
                $"markers: residual after their similarity alignment {100 * check.Rms:0.00}% of the target's diagonal (RMS), worst pair {worst + 1}{name} {100 * check.Residuals[worst]:0.00}%"));
            return check.Enforce(acceptMarkers);
        }

        public static MeshCorrespondence Compute(Vec3[] source, int[] sourceTriangles, Vec3[] target, int[] targetTriangles,
                                                 MarkerSet markers, string markersName, CorrespondenceOptions options,
                                                 TextWriter log, Action<string, double> progress, CancellationToken cancel)
        {
            log ??= TextWriter.Null;
            int rounds = 1 + (options.ClosestPointWeights?.Length ?? 0), done = 0;
            string start = $"correspondence from {markers.Pairs.Count} markers: deforming the source onto the target";
            log.WriteLine(start);
            var unsure = new System.Collections.Generic.List<string>();
            if (options.HoldMarkers)
                for (int i = 0; i < markers.Pairs.Count; i++)
                    if (!options.Holds(markers.Pairs[i]))
                        unsure.Add(FormattableString.Invariant($"{i + 1}{(markers.Pairs[i].Name != null ? $" \"{markers.Pairs[i].Name}\"" : "")} ({markers.Pairs[i].Confidence:0.00})"));
            if (unsure.Count > 0)
                log.WriteLine(FormattableString.Invariant(
                    $"  {unsure.Count} suggested markers with confidence below {options.MinHeldConfidence:0.00} are not held (they align the meshes and match pieces; the surface fit places them): {string.Join(", ", unsure)}. To hold one, check it and remove its confidence (or move it in Unity's marker tool)"));
            progress?.Invoke(start, 0);
            return MeshCorrespondence.Compute(source, sourceTriangles, target, targetTriangles, markers, markersName, options, round =>
            {
                done++;
                log.WriteLine(FormattableString.Invariant(
                    $"  round w_C={round.ClosestPointWeight,-6} energy {round.Energy:G4} (smooth {round.Smoothness:G3}, identity {round.Identity:G3}, closest {round.ClosestPoint:G3}); distance to target mean {round.MeanDistance:E2}, max {round.MaxDistance:E2} × diagonal; {round.Seconds:F2} s"));
                progress?.Invoke(FormattableString.Invariant(
                    $"correspondence: round {done}/{rounds} done (distance to target: mean {round.MeanDistance:P2}, max {round.MaxDistance:P2} of the diagonal)"),
                    (double)done / rounds);
            }, cancel);
        }
    }
}
