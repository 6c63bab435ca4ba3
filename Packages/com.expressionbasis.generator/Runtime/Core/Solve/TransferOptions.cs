namespace ExpressionBasis.Solve
{
    public sealed class TransferOptions
    {
        /// <summary>Hold the vertices that no source expression moves at the target neutral.</summary>
        public bool Pin { get; set; } = true;

        /// <summary>A source vertex counts as moved when some expression displaces it by more than
        /// this fraction of the source neutral's bounding-box diagonal.</summary>
        public double PinTolerance { get; set; } = 1e-6;

        /// <summary>Align the source neutral to the target with a similarity transform first.</summary>
        public bool Align { get; set; } = true;

        /// <summary>What the target's pieces without a counterpart on the source (no marker on
        /// them: its own teeth, eyeballs, lashes, hair cards, clothes) do: stay at the neutral, or
        /// move rigidly with the transferred surface nearest to them (<c>--unmatched-pieces</c>).</summary>
        public UnmatchedPieceMotion UnmatchedPieces { get; set; } = UnmatchedPieceMotion.Stay;

        /// <summary>Target vertices of a piece the template reaches that lie farther than this
        /// fraction of the target's bounding-box diagonal from every triangle the template covers
        /// are held at the neutral (the back of a head and the neck under a face template); the
        /// surface between moves as a light membrane attached to what the template moves.</summary>
        public double HoldDistance { get; set; } = 0.05;

        /// <summary>Locality (issue 8, <see cref="Solve.Locality"/>): each shape moves only where the
        /// template's shape moves, with a smooth falloff; on by default (off: --no-locality).</summary>
        public bool Locality { get; set; } = true;

        /// <summary>Locality's still region: where the template moves by at most this fraction of
        /// the shape's largest motion, the output takes the template's (tiny) motion.</summary>
        public double LocalityStill { get; set; } = 0.01;

        /// <summary>Locality's full region: where the template moves by at least this fraction of the
        /// shape's largest motion, the output is the solve's; smoothstep in between.</summary>
        public double LocalityFull { get; set; } = 0.05;

        /// <summary>Closure (issue 8, Closure.cs): where a source shape brings two surfaces into
        /// contact, the corresponding target points meet. Null turns it off.</summary>
        public ClosureOptions Closure { get; set; } = new ClosureOptions();

        /// <summary>Cores to use (0: all).</summary>
        public int Threads { get; set; }

        /// <summary>Keep a copy of the normal matrix and of the right-hand sides before the solve
        /// in <see cref="TransferResult.LinearSystem"/> (for `bench`, which times other solvers on
        /// the very same system).</summary>
        public bool KeepLinearSystem { get; set; }

        /// <summary>A count of the bytes allocated so far, all threads (`bench` gives
        /// GC.GetTotalAllocatedBytes, which netstandard2.1 lacks); when set, each phase's allocations
        /// are recorded beside its time (TransferResult.Allocations, GenerateResult.Allocations).</summary>
        public System.Func<long> AllocatedBytes { get; set; }

        /// <summary>Every parallel loop's bound: <see cref="Threads"/> where given, else the cores;
        /// never unbounded, which on a loaded machine lets the thread pool's growing thread count
        /// run (and hold buffers for) more shapes at once.</summary>
        public int DegreeOfParallelism => Threads > 0 ? Threads : System.Environment.ProcessorCount;

        /// <summary>Compute <see cref="TransferResult.Statistics"/> (the report's displacements and
        /// gradient residuals, about a tenth of the ICT job). The job turns it off unless a sink
        /// reads them (<see cref="Pipeline.IMeasuredSink"/>); off, Statistics is null.</summary>
        public bool Measure { get; set; } = true;

        /// <summary>These options with <see cref="Measure"/> set to <paramref name="measure"/>
        /// (the caller's are left as they are).</summary>
        public TransferOptions WithMeasure(bool measure)
        {
            if (Measure == measure) return this;
            var copy = (TransferOptions)MemberwiseClone();
            copy.Measure = measure;
            return copy;
        }
    }
}
