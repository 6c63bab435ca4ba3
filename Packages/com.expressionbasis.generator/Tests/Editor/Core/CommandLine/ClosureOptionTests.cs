using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Tests.CommandLineTests
{
    /// <summary>`generate --no-closure`: closure (issue 8) is on by default.</summary>
    public class ClosureOptionTests
    {
        [Test]
        public void ClosureIsOnByDefaultAndNoClosureTurnsItOff()
        {
            using var folder = new TempFolder();
            System.IO.File.WriteAllText(folder.File("smile.obj"), "v 0 0 0\n");
            var Inputs = new[] { "--source-neutral", folder.File("s.obj"), "--source-shapes", folder.File("smile.obj"), "--target-neutral", folder.File("t.obj") };
            var on = Pipeline.CommandLine.ParseGenerate(Inputs);
            Assert.That(on.Closure, Is.True);
            Assert.That(GenerateCommand.Request(on).Transfer.Closure, Is.Not.Null);
            var off = Pipeline.CommandLine.ParseGenerate(new[] { "--no-closure" }.Concat(Inputs));
            Assert.That(off.Closure, Is.False);
            Assert.That(GenerateCommand.Request(off).Transfer.Closure, Is.Null);
        }

        [Test]
        public void UsageNamesIt()
        {
            Assert.That(Pipeline.CommandLine.GenerateUsage, Does.Contain("--no-closure"));
        }
    }

    static class ArrayConcat
    {
        public static string[] Concat(this string[] a, string[] b)
        {
            var r = new string[a.Length + b.Length];
            a.CopyTo(r, 0);
            b.CopyTo(r, a.Length);
            return r;
        }
    }
}
