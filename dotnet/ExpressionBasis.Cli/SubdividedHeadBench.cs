using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// `bench --ict-subdivided DIR`: peak memory of generate on a big job (issue 10): the ICT head
    /// and its 57 expressions subdivided twice (1-to-4 midpoints: 16× the triangles) onto the
    /// seeded identity subdivided the same way, as OBJ files in a temporary folder; generate runs
    /// as a child process of this program, once alone and then as two copies at once, and each
    /// child's peak working set (VmHWM, read from /proc every 20 ms while it runs: growth in its
    /// last 20 ms can be missed) and process wall are printed. Linux only (/proc).
    /// </summary>
    public static class SubdividedHeadBench
    {
        public static int Run(string ict, TextWriter output, TextWriter err)
        {
            if (!File.Exists("/proc/self/status")) throw new UsageException("--ict-subdivided reads peak memory from /proc: Linux only");
            string temp = Path.Combine(Path.GetTempPath(), "expression-basis-bench-" + Guid.NewGuid().ToString("N").Substring(0, 8));
            try
            {
                var (source, shapes, target) = Build(ict, temp, err);
                var neutral = ObjMesh.Read(source, keepLayout: false);
                output.WriteLine($"ICT head subdivided twice: {neutral.VertexCount} vertices, {neutral.TriangleCount} triangles; {shapes.Count} expressions; cores {Environment.ProcessorCount}");
                output.WriteLine($"load average before: {MachineLoad.Averages(3)}");
                foreach (int copies in new[] { 1, 2 })
                {
                    var runs = Enumerable.Range(0, copies).Select(i => Start(source, shapes, target, Path.Combine(temp, $"out{copies}-{i}"))).ToList();
                    var peaks = Watch(runs.Select(r => r.process).ToList());
                    for (int i = 0; i < copies; i++)
                    {
                        var (process, clock, log) = runs[i];
                        if (process.ExitCode != 0) { err.WriteLine(log); throw new InvalidOperationException($"generate exited {process.ExitCode}"); }
                        output.WriteLine($"{copies} at once, copy {i + 1}: peak working set {peaks[i] / 1048576.0:F0} MiB, process wall {clock.Elapsed.TotalSeconds:F1} s");
                    }
                    output.WriteLine($"load average after: {MachineLoad.Averages(3)}");
                }
                return 0;
            }
            finally
            {
                try { Directory.Delete(temp, true); } catch (IOException) { }
            }
        }

        /// <summary>The inputs, written once: subdivided neutral, expressions and target.</summary>
        static (string source, List<string> shapes, string target) Build(string ict, string temp, TextWriter err)
        {
            Directory.CreateDirectory(Path.Combine(temp, "shapes"));
            err.WriteLine("building the subdivided ICT head, its expressions and the target ...");
            var neutral = ObjMesh.Read(IctFolder.Neutral(ict), keepLayout: false);
            var once = new MidpointSubdivision(neutral.VertexCount, neutral.Triangles);
            var twice = new MidpointSubdivision(once.VertexCount, once.Triangles);
            var faces = new List<int[]>(twice.Triangles.Length / 3);
            for (int t = 0; t < twice.Triangles.Length; t += 3) faces.Add(new[] { twice.Triangles[t], twice.Triangles[t + 1], twice.Triangles[t + 2] });
            var mesh = ObjMesh.FromFaces("subdivided", twice.Apply(once.Apply(neutral.Positions)), faces);
            void Write(string path, ExpressionBasis.Geometry.Vec3[] positions) =>
                AtomicFile.WriteAllText(path, MeshToString.Write(mesh, twice.Apply(once.Apply(positions))));
            string source = Path.Combine(temp, "neutral.obj");
            Write(source, neutral.Positions);
            var shapes = new List<string>();
            foreach (var file in IctFolder.ExpressionFiles(ict))
            {
                string path = Path.Combine(temp, "shapes", Path.GetFileName(file));
                Write(path, ObjMesh.Read(file, keepLayout: false).Positions);
                shapes.Add(path);
            }
            string target = Path.Combine(temp, "target.obj");
            Write(target, IctTarget.Build(ict).Positions);
            return (source, shapes, target);
        }

        static (Process process, Stopwatch clock, System.Text.StringBuilder log) Start(string source, List<string> shapes, string target, string output)
        {
            var info = new ProcessStartInfo(Environment.ProcessPath) { RedirectStandardError = true, RedirectStandardOutput = true, UseShellExecute = false };
            // The same program: under `dotnet expression-basis.dll` the host's path comes first.
            string entry = System.Reflection.Assembly.GetEntryAssembly()?.Location;
            if (entry != null && Path.GetFileNameWithoutExtension(Environment.ProcessPath) == "dotnet") info.ArgumentList.Add(entry);
            foreach (var a in new[] { "generate", "--source-neutral", source, "--target-neutral", target, "--out", output, "--quiet", "--source-shapes" }) info.ArgumentList.Add(a);
            foreach (var s in shapes) info.ArgumentList.Add(s);
            var clock = Stopwatch.StartNew();
            var process = Process.Start(info);
            // Both streams read as they come, so that a child that writes much never waits on a full pipe.
            var log = new System.Text.StringBuilder();
            process.OutputDataReceived += (_, _) => { };
            process.ErrorDataReceived += (_, e) => { if (e.Data != null) lock (log) log.AppendLine(e.Data); };
            process.BeginOutputReadLine();
            process.BeginErrorReadLine();
            return (process, clock, log);
        }

        /// <summary>Each process's VmHWM until all have exited.</summary>
        static long[] Watch(List<Process> processes)
        {
            var peak = new long[processes.Count];
            while (true)
            {
                bool running = false;
                for (int i = 0; i < processes.Count; i++)
                {
                    if (processes[i].HasExited) continue;
                    running = true;
                    try
                    {
                        foreach (var line in File.ReadLines($"/proc/{processes[i].Id}/status"))
                            if (line.StartsWith("VmHWM:", StringComparison.Ordinal))
                                peak[i] = Math.Max(peak[i], 1024 * long.Parse(line.Substring(6).Trim().Split(' ')[0], CultureInfo.InvariantCulture));
                    }
                    catch (IOException) { } // it exited meanwhile
                    catch (UnauthorizedAccessException) { }
                }
                if (!running) break;
                Thread.Sleep(20);
            }
            foreach (var p in processes) p.WaitForExit();
            return peak;
        }
    }
}
