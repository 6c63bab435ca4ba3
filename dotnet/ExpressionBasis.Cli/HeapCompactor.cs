using System;
using System.Runtime;
using System.Threading;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// The program's memory bound for big jobs (issue 10: at most 4 GB for the 16×-subdivided head,
    /// alone or two copies at once), without a cost for the others. A watcher thread looks at the
    /// working set every 50 ms; when it passes 1 GiB and 5% more than just after the last
    /// compaction, it has the collector compact the whole heap once, the large-object heap too
    /// (where the arrays of a big mesh live and, swept but never moved, leave holes that grow the
    /// heap). Why not the runtime's System.GC.ConserveMemory, as before: it made every job compact
    /// as it went, and cost the 57-expression ICT job, whose peak is far below any bound, a large
    /// part of its time in `bench --ict` (fastest of three: 1.31 s and 244 MiB with it at load 3.2,
    /// 0.87-0.88 s and 301-320 MiB without at load 1.4-1.9; 0.2-0.3 s in earlier sessions' runs
    /// side by side). The program only: Unity's editor has its own collector.
    /// </summary>
    static class HeapCompactor
    {
        const long Floor = 1L << 30;
        const double Growth = 1.05;
        const int IntervalMilliseconds = 50;

        /// <summary>Starts the watcher (a background thread: it ends with the program).</summary>
        public static void Start()
        {
            var thread = new Thread(Watch) { IsBackground = true, Name = "heap compactor", Priority = ThreadPriority.BelowNormal };
            thread.Start();
        }

        static void Watch()
        {
            long after = 0; // the working set just after the last compaction
            while (true)
            {
                Thread.Sleep(IntervalMilliseconds);
                long now = Environment.WorkingSet;
                if (now < Floor || now < Growth * after) continue;
                GCSettings.LargeObjectHeapCompactionMode = GCLargeObjectHeapCompactionMode.CompactOnce;
                GC.Collect(GC.MaxGeneration, GCCollectionMode.Forced, blocking: true, compacting: true);
                after = Environment.WorkingSet;
            }
        }
    }
}
