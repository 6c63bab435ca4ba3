using System;
using System.IO;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Cli
{
    /// <summary>The program's own entry point (the bench lives only there).</summary>
    [NonParallelizable]
    public class ProgramTests
    {
        static int Run(out string stdout, out string stderr, params string[] args)
        {
            var o = Console.Out;
            var e = Console.Error;
            var ow = new StringWriter();
            var ew = new StringWriter();
            Console.SetOut(ow);
            Console.SetError(ew);
            try { return ExpressionBasis.Cli.Program.Main(args); }
            finally
            {
                Console.SetOut(o);
                Console.SetError(e);
                stdout = ow.ToString();
                stderr = ew.ToString();
            }
        }

        [Test]
        public void HelpForEveryCommand()
        {
            Assert.That(Run(out var main, out _, "--help"), Is.EqualTo(0));
            Assert.That(main, Does.Contain("generate").And.Contain("correspond").And.Contain("bench"));
            Assert.That(Run(out var gen, out _, "generate", "--help"), Is.EqualTo(0));
            Assert.That(gen, Does.Contain("--target-neutral"));
            Assert.That(Run(out var cor, out _, "correspond", "--help"), Is.EqualTo(0));
            Assert.That(cor, Does.Contain("--markers"));
            Assert.That(Run(out var bench, out _, "bench", "--help"), Is.EqualTo(0));
            Assert.That(bench, Does.Contain("--ict"));
        }

        [Test]
        public void NoCommandIsAUsageError()
        {
            Assert.That(Run(out _, out _), Is.EqualTo(ExitCode.Usage));
        }

        [Test]
        public void BenchOnAMissingIctFolderIsAUsageError()
        {
            Assert.That(Run(out _, out var err, "bench", "--ict", "/nonexistent-ict"), Is.EqualTo(ExitCode.Usage));
            Assert.That(err, Does.Contain("generic_neutral_mesh.obj"));
        }

        [Test]
        public void BenchRunsOnTheSampleAndPrintsItsFigures()
        {
            using (var temp = new TempFolder())
            {
                var input = temp.File("in");
                ExpressionBasis.Samples.SampleHeadFiles.Write(input);
                int code = Run(out var output, out var err, "bench", "--source-neutral", Path.Combine(input, "source_neutral.obj"),
                    "--source-shapes", Path.Combine(input, "source_expressions"), "--target-neutral", Path.Combine(input, "target_neutral.obj"),
                    "--out", temp.File("out"));
                Assert.That(code, Is.EqualTo(0), err);
                foreach (var phase in new[] { "read", "gradient operator", "factorization", "solve", "write", "peak memory", "ratio" })
                    Assert.That(output, Does.Contain(phase));
            }
        }
    }
}
