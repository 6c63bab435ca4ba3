using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using ExpressionBasis.Solve;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Transfer
{
    /// <summary>
    /// Closure (issue 8) on the ICT face (vertices 0–9408): a target made from the ICT neutral with
    /// eyes that differ — the lids moved apart (+0.25 cm each, a smooth tanh profile across the
    /// opening, fading out by 2.5 cm from the eye's middle) and the eye region pushed forward
    /// (0.3 cm at the middle, as by eyeballs further forward) — then re-tessellated (midpoint
    /// subdivision: 4× the triangles, the correspondence exact). The lid gap at the middle of the
    /// eye (the blink's contact pair with the widest neutral gap) must close within 95% of the
    /// template's closure. Skipped where ../shared/data is absent.
    /// </summary>
    [Category("ICT")]
    public class IctClosureTests
    {
        static readonly string[] Names = { "eyeBlink_L", "eyeBlink_R", "mouthClose", "mouthPress_L" };

        sealed class Case
        {
            public ObjMesh Face;
            public List<Vec3[]> Shapes;
            public Vec3[] Fitted;           // the deformed neutral (source indices)
            public MidpointSubdivision Sub;
            public Vec3[] Target;
            public (int a, int b)[] Middle; // per eye (eyeBlink_L, eyeBlink_R): the widest contact pair
        }

        static Case _case;

        static Case Build()
        {
            if (_case != null) return _case;
            var ict = SharedData.IctOrIgnore();
            var face = IctFace.Extract(ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false), "face");
            var shapes = Names.Select(n => IctFace.ExtractPositions(ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions)).ToList();
            double diagonal = Bounds.Diagonal(face.Positions);
            // The middle of each eye: of the lid pairs a blink brings together (closed by 70% or
            // more: a looser rule than closure's own, so that the measure does not depend on it),
            // the one widest apart in the neutral.
            var loose = new ClosureOptions { MaxGapRatio = 0.3, ContactTolerance = 0.02 };
            var middle = new (int, int)[2];
            for (int eye = 0; eye < 2; eye++)
            {
                var widest = ContactPairs.Find(face.Positions, shapes[eye], face.Triangles, loose, diagonal)
                                         .OrderByDescending(p => p.NeutralDistance).First();
                middle[eye] = face.Positions[widest.A].Y > face.Positions[widest.B].Y ? (widest.A, widest.B) : (widest.B, widest.A);
            }
            var fitted = face.Positions.ToArray();
            foreach (var (upper, lower) in middle)
            {
                var c = 0.5 * (face.Positions[upper] + face.Positions[lower]);
                for (int v = 0; v < fitted.Length; v++)
                {
                    var q = face.Positions[v];
                    double r2 = ((q.X - c.X) * (q.X - c.X) + (q.Y - c.Y) * (q.Y - c.Y)) / (2.5 * 2.5);
                    if (r2 >= 1) continue;
                    double w = (1 - r2) * (1 - r2);
                    fitted[v] += new Vec3(0, 0.25 * Math.Tanh((q.Y - c.Y) / 0.3) * w, 0.3 * w);
                }
            }
            var sub = new MidpointSubdivision(fitted.Length, face.Triangles);
            _case = new Case { Face = face, Shapes = shapes, Fitted = fitted, Sub = sub, Target = sub.Apply(fitted), Middle = middle };
            return _case;
        }

        static TransferResult Run(Case c, ClosureOptions closure, IReadOnlyList<Vec3[]> shapes = null) => DeformationTransfer.Run(new TransferInput
        {
            SourceNeutral = c.Face.Positions, SourceTriangles = c.Face.Triangles, SourceShapes = shapes ?? c.Shapes,
            TargetNeutral = c.Target, TargetTriangles = c.Sub.Triangles,
            Map = c.Sub.Map(c.Face.Triangles.Length / 3), Vertices = c.Sub.Vertices(), DeformedSource = c.Fitted,
        }, new TransferOptions { Closure = closure });

        static double Closure(Vec3[] neutral, Vec3[] shape, (int a, int b) p) =>
            1 - (shape[p.a] - shape[p.b]).Length / (neutral[p.a] - neutral[p.b]).Length;

        /// <summary>Closure at the middle of each eye: (template, target) for eyeBlink_L and _R.</summary>
        static (double template, double target)[] Measure(Case c, TransferResult result, string label)
        {
            var m = new (double, double)[2];
            for (int eye = 0; eye < 2; eye++)
            {
                var p = c.Middle[eye]; // subdivision keeps the original indices
                double template = Closure(c.Face.Positions, c.Shapes[eye], p);
                double target = Closure(c.Target, result.Shapes[eye], p);
                TestContext.WriteLine($"{label} {Names[eye]}: lid gap at the middle {(c.Face.Positions[p.a] - c.Face.Positions[p.b]).Length:F3} cm on the template, " +
                                      $"{(c.Target[p.a] - c.Target[p.b]).Length:F3} on the target; closed {100 * template:F1}% on the template, {100 * target:F1}% on the target " +
                                      $"({100 * target / template:F1}% of the template's)");
                m[eye] = (template, target);
            }
            return m;
        }

        [Test]
        public void WithoutClosureTheBlinkOfTheOtherEyesFallsShort()
        {
            var c = Build();
            var result = Run(c, null);
            foreach (var (template, target) in Measure(c, result, "without closure"))
                Assert.That(target, Is.LessThan(0.95 * template), "the case needs closure");
        }

        [Test]
        public void BlinkClosesTheLidsOfEyesThatDiffer()
        {
            var c = Build();
            var clock = Stopwatch.StartNew();
            var result = Run(c, new ClosureOptions());
            TestContext.WriteLine($"transfer {clock.Elapsed.TotalSeconds:F2} s; closure plan {result.Closure.PlanSeconds:F3} s, " +
                                  $"solve {result.Closure.SolveSeconds:F3} s, {result.Closure.RowCount} distinct rows");
            for (int e = 0; e < Names.Length; e++)
            {
                TestContext.WriteLine($"{Names[e]}: {result.Closure.Pairs[e].Count} contact pairs, {result.Closure.ConstraintCounts[e]} constraints");
                MeshAssert.AllFinite(result.Shapes[e], Names[e]);
            }
            foreach (var (template, target) in Measure(c, result, "with closure"))
            {
                Assert.That(target, Is.GreaterThanOrEqualTo(0.95 * template));
                Assert.That(target, Is.LessThanOrEqualTo(1.0), "the lids meet, they do not cross");
            }
            Assert.That(result.Closure.Pairs[2].Count, Is.GreaterThan(0), "mouthClose brings the lips together");
        }

        /// <summary>
        /// The whole ICT head (56 pieces, same topology) with the eyeballs 0.4 cm further forward and
        /// the lids over them likewise: the blink's lids meet, and where the target's lid would pass
        /// through the eyeball (where the template's does not) it is pushed back in front of it.
        /// </summary>
        [Test]
        public void EyeballsFurtherForwardThanTheLidsStayBehindTheClosedLid()
        {
            var ict = SharedData.IctOrIgnore();
            var neutral = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var blinks = new[] { "eyeBlink_L", "eyeBlink_R" }.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            var target = neutral.Positions.ToArray();
            for (int v = 21451; v <= 24590; v++) target[v] += new Vec3(0, 0, 0.4); // the eyeballs
            var result = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = neutral.Positions, SourceTriangles = neutral.Triangles, SourceShapes = blinks,
                ShapeNames = new[] { "eyeBlink_L", "eyeBlink_R" }, TargetNeutral = target, TargetTriangles = neutral.Triangles,
            });
            foreach (var w in result.Warnings) TestContext.WriteLine(w);
            for (int e = 0; e < 2; e++)
                TestContext.WriteLine($"eyeBlink {e}: {result.Closure.ConstraintCounts[e]} constraints, pass through: target {result.Closure.PassThroughTarget[e]}, " +
                                      $"template {result.Closure.PassThroughTemplate[e]}, pushed out {result.Closure.PassThroughPushed[e]}, left {result.Closure.PassThroughLeft[e]}; check {result.Closure.CheckSeconds:F2} s, plan {result.Closure.PlanSeconds:F2} s, solve {result.Closure.SolveSeconds:F2} s");
            Assert.That(result.Closure.ConstraintCounts, Has.All.GreaterThan(0));
            Assert.That(result.Closure.PassThroughTarget, Has.All.GreaterThan(Solve.Closure.MinPassThroughToWarn), "the solve alone takes the lids through the eyeballs");
            Assert.That(result.Closure.PassThroughLeft, Has.All.LessThan(Solve.Closure.MinPassThroughToWarn), "after pushing them back out");
            Assert.That(result.Warnings, Has.None.Contains("pass through"));
            // The control: the ICT head onto itself passes through nothing the template does not.
            var same = DeformationTransfer.Run(new TransferInput
            {
                SourceNeutral = neutral.Positions, SourceTriangles = neutral.Triangles, SourceShapes = blinks,
                ShapeNames = new[] { "eyeBlink_L", "eyeBlink_R" }, TargetNeutral = neutral.Positions, TargetTriangles = neutral.Triangles,
            });
            TestContext.WriteLine($"onto itself: pass through {same.Closure.PassThroughTarget[0]}, {same.Closure.PassThroughTarget[1]}");
            Assert.That(same.Closure.PassThroughTarget, Has.All.LessThan(Solve.Closure.MinPassThroughToWarn));
            Assert.That(same.Warnings, Has.None.Contains("pass through"));
        }

        /// <summary>The cost on the whole head (26,719 vertices, 56 pieces, same topology, the
        /// eyeballs forward as above): all 57 expressions, with and without closure (run by hand).</summary>
        [Test, Explicit("timing only")]
        public void TimeForAllExpressionsOnTheWholeHead()
        {
            var ict = SharedData.IctOrIgnore();
            var neutral = ObjMesh.Read(Path.Combine(ict, "generic_neutral_mesh.obj"), keepLayout: false);
            var target = neutral.Positions.ToArray();
            for (int v = 21451; v <= 24590; v++) target[v] += new Vec3(0, 0, 0.4);
            var names = Directory.GetFiles(ict, "*.obj").Select(Path.GetFileNameWithoutExtension)
                                 .Where(n => !n.StartsWith("identity") && !n.StartsWith("generic")).OrderBy(n => n).ToList();
            var all = names.Select(n => ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions).ToList();
            foreach (var on in new[] { false, true, false, true })
            {
                var clock = Stopwatch.StartNew();
                var result = DeformationTransfer.Run(new TransferInput
                {
                    SourceNeutral = neutral.Positions, SourceTriangles = neutral.Triangles, SourceShapes = all, ShapeNames = names,
                    TargetNeutral = target, TargetTriangles = neutral.Triangles,
                }, new TransferOptions { Closure = on ? new ClosureOptions() : null });
                string detail = on ? $"; closure plan {result.Closure.PlanSeconds:F2} s, solve {result.Closure.SolveSeconds:F2} s, check {result.Closure.CheckSeconds:F2} s, " +
                                     $"{result.Closure.RowCount} rows, shapes with constraints: " +
                                     string.Join(", ", Enumerable.Range(0, names.Count).Where(e => result.Closure.ConstraintCounts[e] > 0).Select(e => $"{names[e]} {result.Closure.ConstraintCounts[e]}")) +
                                     $"; warned: {string.Join(", ", result.Warnings.Where(w => w.Contains("pass through")).Select(w => w.Split(':')[0]))}" : "";
                TestContext.WriteLine($"whole head, {all.Count} shapes, closure {on}: {clock.Elapsed.TotalSeconds:F2} s{detail}");
            }
        }

        /// <summary>The cost: all 57 expressions, with and without closure (run by hand).</summary>
        [Test, Explicit("timing only")]
        public void TimeForAllExpressions()
        {
            var c = Build();
            var ict = SharedData.IctOrIgnore();
            var all = Directory.GetFiles(ict, "*.obj").Select(Path.GetFileNameWithoutExtension)
                               .Where(n => !n.StartsWith("identity") && !n.StartsWith("generic")).OrderBy(n => n)
                               .Select(n => IctFace.ExtractPositions(ObjMesh.Read(Path.Combine(ict, n + ".obj"), keepLayout: false).Positions)).ToList();
            foreach (var on in new[] { false, true, false, true })
            {
                var clock = Stopwatch.StartNew();
                var result = Run(c, on ? new ClosureOptions() : null, all);
                string detail = on ? $"; closure plan {result.Closure.PlanSeconds:F2} s, solve {result.Closure.SolveSeconds:F2} s, {result.Closure.RowCount} rows, " +
                                     $"{result.Closure.ConstraintCounts.Count(k => k > 0)} shapes with constraints, most {result.Closure.ConstraintCounts.Max()}" : "";
                TestContext.WriteLine($"{all.Count} shapes, closure {on}: {clock.Elapsed.TotalSeconds:F2} s{detail}");
            }
        }
    }
}
