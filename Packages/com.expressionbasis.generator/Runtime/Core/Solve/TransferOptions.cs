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

        /// <summary>Locality (issue 8, <see cref="Solve.Locality"/>): each shape moves only where the
        /// template's shape moves, with a smooth falloff; on by default (off: --no-locality).</summary>
        public bool Locality { get; set; } = true;

        /// <summary>Locality's still region: where the template moves by at most this fraction of
        /// the shape's largest motion, the output takes the template's (tiny) motion.</summary>
        public double LocalityStill { get; set; } = 0.01;

        /// <summary>Locality's full region: where the template moves by at least this fraction of the
        /// shape's largest motion, the output is the solve's; smoothstep in between.</summary>
        public double LocalityFull { get; set; } = 0.05;

        /// <summary>Cores to use (0: all).</summary>
        public int Threads { get; set; }
    }
}
