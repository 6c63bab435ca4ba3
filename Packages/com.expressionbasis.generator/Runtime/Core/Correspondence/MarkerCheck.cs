using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;

namespace ExpressionBasis.Correspondence
{
    /// <summary>
    /// How well the markers agree with one similarity (scale, rotation, translation): after the
    /// fit from the markers, each pair's residual ‖s R p + t − q‖, as a fraction of the target's
    /// bounding-box diagonal. Markers where they should be leave only the two faces' difference in
    /// shape (measured: 0.48% RMS for the ICT landmarks between two people, 3.7% between the
    /// sample's two heads of very different proportions); markers swapped left/right or written
    /// 1-based leave many times that (11–27%), and a correspondence that looks plausible but is
    /// wrong (a smile mid-lip, the blink on the wrong eye). The RMS decides:
    /// above <see cref="WarnRms"/> a warning, above <see cref="RefuseRms"/> a refusal (exit 3)
    /// unless accepted. Two common mistakes are recognised: a fit allowed to mirror that is much
    /// better (pairs swapped left/right), every index shifted by one that is much better (1-based).
    /// A recognised mistake is said in the warning or the refusal; below <see cref="WarnRms"/> it
    /// is a warning of its own (an off-by-one source index may move a few markers far while the
    /// RMS stays low), though never below <see cref="DiagnoseAboveRms"/>.
    /// </summary>
    public sealed class MarkerCheck
    {
        /// <summary>RMS residual, as a fraction of the target's diagonal, above which the markers are
        /// warned about (stderr, the report, the Unity window).</summary>
        public const double WarnRms = 0.04;
        /// <summary>… and above which they are refused, unless accepted (--accept-markers).</summary>
        public const double RefuseRms = 0.10;
        /// <summary>A mistake is recognised when correcting it gives at most this fraction of the
        /// RMS residual, and a residual that would not be refused (at most <see cref="RefuseRms"/>:
        /// a stylised character may fit its template loosely even with the right markers).</summary>
        public const double MuchBetter = 0.5;
        /// <summary>Below this RMS (relative to the diagonal) no mistake is looked for: the markers
        /// agree as well as markers on two different faces can.</summary>
        public const double DiagnoseAboveRms = 0.01;
        /// <summary>How many of the worst pairs messages and the report name.</summary>
        public const int WorstCount = 5;

        public const string AcceptHint = "pass --accept-markers to use them anyway (in the Unity window: tick \"Accept markers with a large residual\")";

        /// <summary>Names the markers in messages (their file, or the Unity asset).</summary>
        public string File { get; private set; }
        public MarkerSet Markers { get; private set; }
        /// <summary>The target's bounding-box diagonal: every residual is relative to it.</summary>
        public double TargetDiagonal { get; private set; }
        /// <summary>The similarity fitted to the markers (rotation proper).</summary>
        public SimilarityTransform Fit { get; private set; }
        /// <summary>Each pair's residual after <see cref="Fit"/>, as a fraction of the target's diagonal.</summary>
        public double[] Residuals { get; private set; }
        /// <summary>The root mean square of <see cref="Residuals"/>.</summary>
        public double Rms { get; private set; }
        /// <summary>Pair indices (0-based), worst first, at most <see cref="WorstCount"/>.</summary>
        public int[] Worst { get; private set; }
        /// <summary>The RMS residual of the best fit allowed to mirror (relative to the diagonal); it
        /// equals <see cref="Rms"/> when the best such fit is a rotation.</summary>
        public double MirroredRms { get; private set; }
        /// <summary>The best RMS residual with indices shifted by −1 (source, target or both, where
        /// every shifted index exists); NaN when no shift is possible.</summary>
        public double ShiftedRms { get; private set; } = double.NaN;
        /// <summary>Which indices the best shift moved: "source", "target" or "both"; null when none.</summary>
        public string ShiftedSide { get; private set; }
        /// <summary>The recognised mistakes, each a sentence; empty when none (or the fit is good).</summary>
        public List<string> Diagnoses { get; } = new List<string>();
        /// <summary>True when the markers were above <see cref="RefuseRms"/> and used anyway.</summary>
        public bool Accepted { get; private set; }
        /// <summary>What <see cref="Enforce"/> found worth a warning (for GenerateResult.Warnings,
        /// stderr, the report and the Unity window); empty for good markers.</summary>
        public List<string> Warnings { get; } = new List<string>();

        public bool Loose => Rms > WarnRms;
        public bool Refused => Rms > RefuseRms;
        public bool LooksMirrored { get; private set; }
        public bool LooksOneBased { get; private set; }

        /// <summary>Fits, measures and diagnoses; throws nothing (see <see cref="Enforce"/>). The
        /// markers must be valid (<see cref="MeshCorrespondence.Validate"/>).</summary>
        public static MarkerCheck Run(IReadOnlyList<Vec3> source, IReadOnlyList<Vec3> target, MarkerSet markers, string file)
        {
            var c = new MarkerCheck { File = file, Markers = markers, TargetDiagonal = Bounds.Diagonal(target) };
            double d = c.TargetDiagonal > 0 ? c.TargetDiagonal : 1;
            var pairs = markers.Pairs;
            var s = pairs.Select(p => source[p.Source]).ToList();
            var t = pairs.Select(p => target[p.Target]).ToList();
            c.Fit = SimilarityTransform.Fit(s, t);
            c.Residuals = new double[pairs.Count];
            for (int i = 0; i < pairs.Count; i++) c.Residuals[i] = (c.Fit.Apply(s[i]) - t[i]).Length / d;
            c.Rms = c.Fit.RmsError / d;
            c.Worst = Enumerable.Range(0, pairs.Count).OrderByDescending(i => c.Residuals[i]).ThenBy(i => i).Take(WorstCount).ToArray();

            var mirrored = SimilarityTransform.Fit(s, t, allowReflection: true);
            c.MirroredRms = Math.Min(c.Rms, mirrored.RmsError / d);

            bool sourceShift = pairs.All(p => p.Source >= 1), targetShift = pairs.All(p => p.Target >= 1);
            foreach (var (side, ds, dt) in new[] { ("source", 1, 0), ("target", 0, 1), ("both", 1, 1) })
            {
                if ((ds == 1 && !sourceShift) || (dt == 1 && !targetShift)) continue;
                var fit = SimilarityTransform.Fit(pairs.Select(p => source[p.Source - ds]).ToList(), pairs.Select(p => target[p.Target - dt]).ToList());
                double rms = fit.RmsError / d;
                if (double.IsNaN(c.ShiftedRms) || rms < c.ShiftedRms) { c.ShiftedRms = rms; c.ShiftedSide = side; }
            }

            if (c.Rms > DiagnoseAboveRms)
            {
                c.LooksMirrored = Recognised(c.MirroredRms, c.Rms);
                c.LooksOneBased = !double.IsNaN(c.ShiftedRms) && Recognised(c.ShiftedRms, c.Rms);
                var found = new List<(double rms, string text)>();
                if (c.LooksMirrored)
                    found.Add((c.MirroredRms, $"the markers look swapped left/right: a mirrored fit matches {Times(c.Rms, c.MirroredRms)} better " +
                                              $"(residual {Percent(c.MirroredRms)}); check that the *_L markers are on the character's left on both meshes"));
                if (c.LooksOneBased)
                {
                    string which = c.ShiftedSide == "both" ? "the indices look 1-based" : $"the {c.ShiftedSide} indices look 1-based";
                    found.Add((c.ShiftedRms, $"{which} (OBJ's numbering): every {(c.ShiftedSide == "both" ? "" : c.ShiftedSide + " ")}index less one fits " +
                                             $"{Times(c.Rms, c.ShiftedRms)} better (residual {Percent(c.ShiftedRms)}); marker files use 0-based indices (subtract 1)"));
                }
                c.Diagnoses.AddRange(found.OrderBy(f => f.rms).Select(f => f.text));
            }
            return c;
        }

        static bool Recognised(double corrected, double rms) => corrected <= MuchBetter * rms && corrected <= RefuseRms;

        /// <summary>Above <see cref="RefuseRms"/> without <paramref name="accept"/>: a
        /// <see cref="MarkerException"/>. Otherwise fills <see cref="Warnings"/> (none for a good fit).</summary>
        public MarkerCheck Enforce(bool accept)
        {
            Warnings.Clear();
            if (Refused && !accept) throw new MarkerException(File, 0, RefusalText());
            Accepted = Refused;
            if (Loose || Diagnoses.Count > 0) Warnings.Add(WarningText());
            return this;
        }

        /// <summary>"residual 12.3% of the target's bounding-box diagonal (RMS …)".</summary>
        public string Summary() =>
            $"after the markers' similarity alignment their residual is {Percent(Rms)} of the target's bounding-box diagonal (RMS; " +
            $"warned above {Percent(WarnRms, 0)}, refused above {Percent(RefuseRms, 0)})";

        string RefusalText() =>
            $"the markers do not fit the target: {Summary()}. {DiagnosisText()}Worst pairs: {WorstText()}. " +
            $"Fix the markers, or {AcceptHint}";

        string WarningText() =>
            $"{File}: {(Refused ? "markers accepted (--accept-markers) although they do not fit the target" : Loose ? "the markers fit the target loosely" : "the markers look mistaken")}: {Summary()}. " +
            $"{DiagnosisText()}Worst pairs: {WorstText()}";

        /// <summary>For markers out of range: a hint when they look 1-based (some index on a side is
        /// exactly that mesh's vertex count, none is 0); "" otherwise.</summary>
        public static string OutOfRangeHint(MarkerSet markers, int sourceVertexCount, int targetVertexCount)
        {
            if (markers.Pairs.Count == 0) return "";
            bool source = markers.Pairs.Max(p => p.Source) == sourceVertexCount && markers.Pairs.Min(p => p.Source) >= 1;
            bool target = markers.Pairs.Max(p => p.Target) == targetVertexCount && markers.Pairs.Min(p => p.Target) >= 1;
            if (!source && !target) return "";
            string side = source && target ? "the indices" : source ? "the source indices" : "the target indices";
            return $"; {side} look 1-based (OBJ's numbering: the last vertex is {(source ? sourceVertexCount : targetVertexCount)} there, and no marker is on vertex 0): " +
                   "marker files use 0-based indices (subtract 1)";
        }

        string DiagnosisText() => Diagnoses.Count == 0 ? "" : string.Join("; ", Diagnoses.Select(Capitalised)) + ". ";

        static string Capitalised(string s) => s.Length == 0 ? s : char.ToUpperInvariant(s[0]) + s.Substring(1);

        /// <summary>"pair 37 ("mouth corner L"): source 2245 → target 8123, 23.1%; …".</summary>
        public string WorstText() => string.Join("; ", Worst.Select(i =>
        {
            var p = Markers.Pairs[i];
            string label = p.Name != null ? $"pair {i + 1} (\"{p.Name}\")" : $"pair {i + 1}";
            return $"{label}: source {p.Source} → target {p.Target}, {Percent(Residuals[i])}";
        }));

        /// <summary>A fraction as a percentage: "12.3%", "0.48%", "4%".</summary>
        static string Percent(double fraction, int decimals = 1) =>
            (100 * fraction).ToString(decimals == 0 ? "0.##" : 100 * fraction < 1 ? "0.00" : "0.0", CultureInfo.InvariantCulture) + "%";

        /// <summary>"23×", "6.4×"; "over 1000×" for a correction that fits (nearly) exactly.</summary>
        static string Times(double a, double b) =>
            !(a < 1000 * b) ? "over 1000×" : (a / b).ToString(a / b >= 10 ? "0" : "0.0", CultureInfo.InvariantCulture) + "×";

        /// <summary>The report's "markers" object: the RMS and the worst pairs, relative to the target's diagonal.</summary>
        public void WriteJson(JsonWriter w)
        {
            w.BeginObject()
             .Property("pairs", Markers.Pairs.Count)
             .Property("targetDiagonal", TargetDiagonal)
             .Property("rmsResidual", Rms)
             .Property("warnAbove", WarnRms)
             .Property("refuseAbove", RefuseRms)
             .Property("status", Refused ? (Accepted ? "accepted" : "refused") : Loose ? "loose" : "good")
             .Property("mirroredRmsResidual", MirroredRms);
            w.Name("shiftedRmsResidual");
            if (double.IsNaN(ShiftedRms)) w.String(null); else w.Number(ShiftedRms);
            w.Property("shiftedSide", ShiftedSide);
            w.Name("diagnoses").BeginArray();
            foreach (var d in Diagnoses) w.String(d);
            w.EndArray();
            w.Name("worstPairs").BeginArray();
            foreach (int i in Worst)
            {
                var p = Markers.Pairs[i];
                w.BeginObject().Property("pair", i + 1);
                if (p.Name != null) w.Property("name", p.Name);
                w.Property("source", p.Source).Property("target", p.Target).Property("residual", Residuals[i]).EndObject();
            }
            w.EndArray().EndObject();
        }
    }
}
