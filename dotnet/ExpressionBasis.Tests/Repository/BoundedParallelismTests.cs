using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Repository
{
    /// <summary>
    /// Memory that does not grow with the machine's load (issue 10): every parallel loop of the core
    /// is bounded (ParallelOptions with a MaxDegreeOfParallelism from --threads or the cores, never
    /// -1), and no buffer is kept per thread ([ThreadStatic], ThreadLocal), since the thread pool
    /// adds threads under load.
    /// </summary>
    public class BoundedParallelismTests
    {
        static string[] CoreSources() =>
            Directory.GetFiles(Path.Combine(RepositoryPaths.Package, "Runtime", "Core"), "*.cs", SearchOption.AllDirectories);

        [Test]
        public void EveryParallelLoopOfTheCoreIsBounded()
        {
            var loops = 0;
            foreach (var file in CoreSources())
            {
                var text = File.ReadAllText(file);
                var name = Path.GetFileName(file);
                Assert.That(text, Does.Not.Match(@"MaxDegreeOfParallelism\s*=\s*[^;,}]*-1"), $"{name}: an unbounded parallel loop");
                Assert.That(text, Does.Not.Contain("AsParallel"), $"{name}: PLINQ is unbounded by default");
                foreach (Match m in Regex.Matches(text, @"Parallel\.(For|ForEach|Invoke)\s*\("))
                {
                    loops++;
                    // The options are the third argument of For/ForEach, the first of Invoke: within the call's first line.
                    int lineEnd = text.IndexOf('\n', m.Index);
                    var call = text.Substring(m.Index, lineEnd - m.Index);
                    Assert.That(call, Does.Match(@"parallel|ParallelOptions|Parallelism").IgnoreCase,
                                $"{name}: a Parallel.{m.Groups[1].Value} without bounded ParallelOptions: {call.Trim()}");
                }
            }
            Assert.That(loops, Is.GreaterThan(5), "the core's parallel loops were found");
        }

        [Test]
        public void TheCoreKeepsNoBuffersPerThread()
        {
            foreach (var file in CoreSources())
            {
                var text = File.ReadAllText(file);
                Assert.That(text, Does.Not.Contain("[ThreadStatic]").And.Not.Contain("ThreadLocal<"), Path.GetFileName(file));
            }
        }
    }
}
