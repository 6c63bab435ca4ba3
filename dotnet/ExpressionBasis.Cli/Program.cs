using System;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Cli
{
    /// <summary>`expression-basis`: the core's command line, plus the benchmark.</summary>
    public static class Program
    {
        public static int Main(string[] args)
        {
            if (args.Length > 0 && args[0] == "bench")
                return Bench.Run(new ArraySegment<string>(args, 1, args.Length - 1), Console.Out, Console.Error);
            return CommandLine.Run(args, Console.Out, Console.Error);
        }
    }
}
