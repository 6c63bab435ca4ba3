using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// `bench --suggest DIR`: `suggest-markers` from the whole ICT head (26,719 vertices, the 68
    /// landmarks) onto a seeded identity's face re-tessellated and subdivided (37,280 vertices),
    /// moved into metres, Z-up; prints the command's phases from its report and how far the
    /// suggestions are from the true landmarks.
    /// </summary>
    public static class SuggestBench
    {
        public static int Run(string ict, TextWriter output, TextWriter err)
        {
            var template = ObjMesh.Read(IctFolder.Neutral(ict), keepLayout: false);
            var person = IctFace.Extract(IctTarget.Build(ict), "person");
            var retessellated = IctFace.Retessellate(person, 7, out var permutation);
            var sub = new MidpointSubdivision(retessellated.VertexCount, retessellated.Triangles);
            var rx = new Mat3(1, 0, 0, 0, 0, -1, 0, 1, 0);
            var positions = sub.Apply(retessellated.Positions).Select(p => 0.01 * (rx * p) + new Vec3(0.3, -0.2, 1.1)).ToArray();
            var target = ObjMesh.FromFaces("target", positions, Enumerable.Range(0, sub.Triangles.Length / 3).Select(t => new[] { sub.Triangles[3 * t], sub.Triangles[3 * t + 1], sub.Triangles[3 * t + 2] }).ToList());
            var landmarks = IctLandmarks.Read(ict);

            var temp = Path.Combine(Path.GetTempPath(), "expression-basis-bench-" + Guid.NewGuid().ToString("N").Substring(0, 8));
            try
            {
                var files = new Dictionary<string, string>();
                foreach (var name in new[] { "template.obj", "target.obj", "landmarks.json", "markers.json", "report.json" }) files[name] = Path.Combine(temp, name);
                AtomicFile.WriteAllText(files["template.obj"], MeshToString.Write(template, template.Positions));
                AtomicFile.WriteAllText(files["target.obj"], MeshToString.Write(target, target.Positions));
                AtomicFile.WriteAllText(files["landmarks.json"], landmarks.ToJson());
                output.WriteLine($"template: the ICT head, {template.VertexCount} vertices; target: a seeded identity's face re-tessellated and subdivided, {target.VertexCount} vertices, metres, Z-up; cores: {Environment.ProcessorCount}");
                var args = new[] { "suggest-markers", "--source-neutral", files["template.obj"], "--landmarks", files["landmarks.json"],
                                   "--target-neutral", files["target.obj"], "--out", files["markers.json"], "--report", files["report.json"], "--quiet" };
                var process = System.Diagnostics.Process.GetCurrentProcess();
                var cpuBefore = process.TotalProcessorTime;
                var clock = System.Diagnostics.Stopwatch.StartNew();
                int code = CommandLine.Run(args, TextWriter.Null, err);
                double seconds = clock.Elapsed.TotalSeconds;
                process.Refresh();
                double cpu = (process.TotalProcessorTime - cpuBefore).TotalSeconds;
                if (code != 0) return code;
                var report = (Dictionary<string, object>)JsonReader.Parse(File.ReadAllText(files["report.json"]), out _);
                output.WriteLine(FormattableString.Invariant($"suggest-markers: {seconds:F2} s wall, {cpu:F2} s processor (goal < 5 s on 2 cores); load {MachineLoad.Averages()}"));
                foreach (var kv in (Dictionary<string, object>)report["phases"])
                    output.WriteLine(string.Format(CultureInfo.InvariantCulture, "    {0,-20}{1,8:F3}", kv.Key, (double)kv.Value));
                var rounds = ((List<object>)report["rounds"]).Cast<Dictionary<string, object>>().ToList();
                output.WriteLine(FormattableString.Invariant($"  fit rounds: {rounds.Count}, ") + string.Join(", ", rounds.Select(r =>
                    string.Format(CultureInfo.InvariantCulture, "w {0:G3}: {1:F2} s", (double)r["closestPointWeight"], (double)r["seconds"]))));
                var pose = (Dictionary<string, object>)report["pose"];
                output.WriteLine(string.Format(CultureInfo.InvariantCulture, "  pose: residual {0:E2}, lead {1:F1}, ambiguous {2}", (double)pose["residual"], (double)pose["lead"], pose["ambiguous"]));
                // Each pair against its own landmark's true vertex (by source vertex: a landmark left out shifts the order).
                var markers = Correspondence.MarkerSet.Read(files["markers.json"]);
                double diagonal = Bounds.Diagonal(positions);
                var d = markers.Pairs.Select(m => (positions[m.Target] - positions[permutation[m.Source]]).Length / diagonal).OrderBy(x => x).ToList();
                output.WriteLine(FormattableString.Invariant($"  suggested markers from the true landmarks: median {100 * d[d.Count / 2]:F2}%, worst {100 * d.Last():F2}% of the diagonal"));
                return 0;
            }
            finally
            {
                try { Directory.Delete(temp, true); } catch (IOException) { }
            }
        }
    }
}
