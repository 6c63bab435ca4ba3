using System;
using System.Runtime.InteropServices;
using System.Threading;
using ExpressionBasis.IO;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Cli
{
    /// <summary>`expression-basis`: the command line shared with Unity's batch mode, plus the
    /// benchmark, with Ctrl-C and SIGTERM turned into a cancellation.</summary>
    public static class Program
    {
        /// <summary>How long a cancelled run may take to reach its next phase before the process
        /// ends without it.</summary>
        static readonly TimeSpan GracePeriod = TimeSpan.FromSeconds(3);

        /// <summary>The program's commands: those of <see cref="CommandLine"/> (shared with Unity's
        /// batch mode) and the two only this program has, `bench` and `gltf-preview`.</summary>
        public static int Run(string[] args, System.IO.TextWriter output, System.IO.TextWriter err, CancellationToken cancel = default)
        {
            var rest = args.Length > 0 ? new ArraySegment<string>(args, 1, args.Length - 1) : new ArraySegment<string>(args);
            if (args.Length > 0 && args[0] == "bench") return Bench.Run(rest, output, err);
            if (args.Length > 0 && args[0] == "gltf-preview") return GltfPreview.Run(rest, output, err);
            return CommandLine.Run(args, output, err, cancel);
        }

        public static int Main(string[] args)
        {
            HeapCompactor.Start();
            using var cancel = new CancellationTokenSource();
            int signalled = 0;
            // The runtime's default for SIGINT/SIGTERM ends the process at once, leaving hidden
            // temporary files behind; here a signal cancels the job, which removes its own
            // temporaries and returns 130 (SIGINT) or 143 (SIGTERM), as a shell reports them.
            void OnSignal(PosixSignalContext context, int code)
            {
                context.Cancel = true;
                if (Interlocked.CompareExchange(ref signalled, code, 0) != 0) return;
                cancel.Cancel();
                // A phase that cannot look at the token (a read blocked on a slow share or a FIFO)
                // must not keep the process alive: after a grace period it ends here.
                new Thread(() =>
                {
                    Thread.Sleep(GracePeriod);
                    AtomicFile.DeleteOwnTemporaries();
                    Console.Error.WriteLine("cancelled: nothing half-written was left behind");
                    Environment.Exit(code);
                }) { IsBackground = true }.Start();
            }
            using var sigint = PosixSignalRegistration.Create(PosixSignal.SIGINT, c => OnSignal(c, ExitCode.Cancelled));
            using var sigterm = PosixSignalRegistration.Create(PosixSignal.SIGTERM, c => OnSignal(c, ExitCode.Terminated));
            int result = Run(args, Console.Out, Console.Error, cancel.Token);
            int signal = Volatile.Read(ref signalled);
            return signal != 0 ? signal : result;
        }
    }
}
