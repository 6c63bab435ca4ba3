using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Cli
{
    /// <summary>The built program under SIGINT and SIGTERM: it cancels, removes its own temporary
    /// files and exits 130 or 143, as a shell reports those signals (Linux and macOS only).</summary>
    [NonParallelizable]
    public class SignalTests
    {
        static string Program => Path.Combine(TestContext.CurrentContext.TestDirectory, "expression-basis.dll");

        static void RequirePosix()
        {
            if (OperatingSystem.IsWindows()) Assert.Ignore("POSIX signals only");
            if (!File.Exists("/usr/bin/mkfifo") && !File.Exists("/bin/mkfifo")) Assert.Ignore("needs mkfifo");
        }

        static void Shell(string command, string args)
        {
            using var p = Process.Start(new ProcessStartInfo(command, args) { UseShellExecute = false })!;
            p.WaitForExit();
            Assert.That(p.ExitCode, Is.EqualTo(0), $"{command} {args}");
        }

        [TestCase("TERM", ExitCode.Terminated)]
        [TestCase("INT", ExitCode.Cancelled)]
        public void ASignalCancelsTheRunAndExitsWithItsCode(string signal, int expected)
        {
            RequirePosix();
            using var temp = new TempFolder();
            var input = temp.File("input");
            ExpressionBasis.Samples.SampleHeadFiles.Write(input);
            // A target that is a FIFO nobody writes to: the run blocks in its read phase, which is
            // where a signal finds a long job on a slow disk or network share.
            var fifo = temp.File("target.obj");
            Shell("mkfifo", fifo);
            var output = temp.File("out");
            var start = new ProcessStartInfo("dotnet")
            {
                UseShellExecute = false, RedirectStandardError = true, RedirectStandardOutput = true,
            };
            foreach (var a in new[] { Program, "generate", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                                      "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", fifo, "--out", output })
                start.ArgumentList.Add(a);
            using var run = new Process { StartInfo = start };
            var stderr = new System.Text.StringBuilder();
            using var reading = new System.Threading.ManualResetEventSlim();
            run.ErrorDataReceived += (_, e) =>
            {
                if (e.Data == null) return;
                lock (stderr) stderr.AppendLine(e.Data);
                if (e.Data.StartsWith("reading", StringComparison.Ordinal)) reading.Set();
            };
            run.Start();
            run.BeginErrorReadLine();
            run.BeginOutputReadLine();
            // Signal once the job is reading (its first progress line): it then waits on the FIFO.
            Assert.That(reading.Wait(TimeSpan.FromSeconds(60)), Is.True, "the run starts reading");
            System.Threading.Thread.Sleep(300);
            Assert.That(run.HasExited, Is.False, "the run waits on the FIFO");
            Shell("kill", $"-{signal} {run.Id}");
            Assert.That(run.WaitForExit(30_000), Is.True, "the run ends after the signal, even while blocked in a read");
            run.WaitForExit();
            string err;
            lock (stderr) err = stderr.ToString();
            Assert.That(run.ExitCode, Is.EqualTo(expected), err);
            Assert.That(err, Does.Contain("cancelled"));
            Assert.That(Directory.Exists(output) ? Directory.GetFiles(output, "*", SearchOption.AllDirectories) : new string[0], Is.Empty,
                        "nothing half-written, no temporaries");
        }
    }
}
