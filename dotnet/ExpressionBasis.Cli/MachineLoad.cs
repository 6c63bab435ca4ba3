using System;
using System.IO;
using System.Linq;

namespace ExpressionBasis.Cli
{
    /// <summary>The machine's load averages where the system says them (Linux /proc/loadavg), for
    /// the benches to print beside their figures: the machine may be shared, and every time
    /// depends on what else runs.</summary>
    static class MachineLoad
    {
        /// <summary>The first <paramref name="count"/> of the 1-, 5- and 15-minute load averages,
        /// space-separated; "?" where the system does not say.</summary>
        public static string Averages(int count = 1)
        {
            try { return string.Join(" ", File.ReadAllText("/proc/loadavg").Split(' ').Take(count)); }
            catch (IOException) { return "?"; }
            catch (UnauthorizedAccessException) { return "?"; }
        }
    }
}
