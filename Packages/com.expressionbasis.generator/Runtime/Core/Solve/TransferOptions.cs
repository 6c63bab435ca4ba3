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

        /// <summary>Closure (issue 8, Closure.cs): where a source shape brings two surfaces into
        /// contact, the corresponding target points meet. Null turns it off.</summary>
        public ClosureOptions Closure { get; set; } = new ClosureOptions();

        /// <summary>Cores to use (0: all).</summary>
        public int Threads { get; set; }
    }
}
