using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Closure's contact search over every shape (<see cref="ContactSearch"/>), which reads the
    /// template alone, run beside the target's setup instead of after it. The setup (the gradient
    /// operator, the pair weights, the fixed vertices, the normal equations) is one thread's work,
    /// so with two or more threads allowed a core sits idle through it: one worker starts on the
    /// shapes at once, and at <see cref="Join"/> the calling thread and the rest of the allowed
    /// threads take the shapes that are left. Never more threads at once than the transfer may use
    /// (<see cref="TransferOptions.DegreeOfParallelism"/>); with one, everything runs at Join.
    /// Each shape's search is independent, so the pairs are the same whichever thread finds them.
    /// </summary>
    sealed class OverlappedContactSearch
    {
        readonly TransferInput _input;
        readonly ClosureOptions _options;
        readonly double _diagonal;
        readonly int _threads;
        readonly CancellationToken _cancel;
        readonly List<ContactPair>[] _pairs;
        readonly Task _early;
        volatile ContactSearch _search; // made by the early worker, or at Join with one thread
        int _next = -1;
        long _ticks;                    // summed search time, all threads

        public OverlappedContactSearch(TransferInput input, ClosureOptions options, double sourceDiagonal, int threads, CancellationToken cancel)
        {
            _input = input;
            _options = options;
            _diagonal = sourceDiagonal;
            _threads = Math.Max(1, threads);
            _cancel = cancel;
            _pairs = new List<ContactPair>[input.SourceShapes.Count];
            if (_threads < 2) return;
            _early = Task.Run(() =>
            {
                long start = Stopwatch.GetTimestamp();
                var search = Closure.NewContactSearch(input, options);
                Interlocked.Add(ref _ticks, Stopwatch.GetTimestamp() - start);
                _search = search;
                Work(search);
            }, cancel);
            // Observed even when the transfer fails before Join (that failure is the one reported).
            _early.ContinueWith(t => _ = t.Exception, TaskContinuationOptions.OnlyOnFaulted);
        }

        /// <summary>Seconds of search work, summed over the threads that did it.</summary>
        public double WorkSeconds => Interlocked.Read(ref _ticks) / (double)Stopwatch.Frequency;

        void Work(ContactSearch search)
        {
            var worker = search.NewWorker();
            int e;
            while ((e = Interlocked.Increment(ref _next)) < _pairs.Length)
            {
                _cancel.ThrowIfCancellationRequested();
                long start = Stopwatch.GetTimestamp();
                _pairs[e] = search.Find(_input.SourceShapes[e], _diagonal, worker);
                Interlocked.Add(ref _ticks, Stopwatch.GetTimestamp() - start);
            }
        }

        /// <summary>Every shape's pairs, once the shapes still left are done by the calling thread
        /// and the allowed threads beside the early worker.</summary>
        public List<ContactPair>[] Join()
        {
            var search = _search;
            if (_early != null && search == null)
            {
                // Still making its search object: the early worker does all of it (a few milliseconds more).
                _early.GetAwaiter().GetResult();
                return _pairs;
            }
            int helpers = _early != null ? _threads - 1 : _threads;
            if (search == null)
            {
                long start = Stopwatch.GetTimestamp();
                search = Closure.NewContactSearch(_input, _options);
                Interlocked.Add(ref _ticks, Stopwatch.GetTimestamp() - start);
            }
            Parallel.For(0, helpers, new ParallelOptions { MaxDegreeOfParallelism = helpers, CancellationToken = _cancel }, _ => Work(search));
            _early?.GetAwaiter().GetResult();
            return _pairs;
        }
    }
}
