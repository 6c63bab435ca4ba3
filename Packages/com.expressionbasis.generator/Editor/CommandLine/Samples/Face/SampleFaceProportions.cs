namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The proportions and tessellation of a <see cref="SampleFace"/>. Lengths are fractions of
    /// <see cref="Size"/> (the head's radius); feature positions are in face coordinates (u, v):
    /// the x and y of the head's unit direction, u toward the character's left, v up.
    /// </summary>
    public sealed class SampleFaceProportions
    {
        public double Size = 10, Width = 0.80, Height = 1.0, Depth = 0.92;
        public double Nose = 1.0, Brow = 1.0, Cheekbones = 1.0, Chin = 1.0, Lips = 1.0, JawTaper = 0.22;
        public double EyeSpacing = 0.34, EyeHeight = 0.20, EyeHalfWidth = 0.13, EyeOpening = 0.13, EyeRadius = 0.135;
        public double MouthHeight = -0.42, MouthHalfWidth = 0.21;
        public double NeckRadius = 0.42;
        /// <summary>Tessellation: rings from crown to neck, segments around, and each eyeball's rings and segments.</summary>
        public int Rings = 52, Segments = 88, EyeRings = 12, EyeSegments = 16;

        /// <summary>The source face of the built-in sample.</summary>
        public static SampleFaceProportions Source => new SampleFaceProportions();

        /// <summary>Another character on the same topology: broader, shorter, a bigger nose and chin.
        /// (Where the eyes and mouth are cut stays the source's, in face coordinates: that fixes the topology.)</summary>
        public static SampleFaceProportions Target => new SampleFaceProportions
        {
            Size = 11, Width = 0.90, Height = 0.90, Depth = 0.88,
            Nose = 1.45, Brow = 1.5, Cheekbones = 1.6, Chin = 1.6, Lips = 1.3, JawTaper = 0.10,
            EyeOpening = 0.14, EyeRadius = 0.125, NeckRadius = 0.47,
        };

        /// <summary>A third character of other proportions and another tessellation (so the
        /// transfer needs markers and the correspondence): narrower and longer, a small chin.</summary>
        public static SampleFaceProportions OtherTopology => new SampleFaceProportions
        {
            Size = 9.5, Width = 0.74, Height = 1.08, Depth = 0.95,
            Nose = 1.2, Brow = 0.7, Cheekbones = 1.3, Chin = 0.7, Lips = 0.8, JawTaper = 0.30,
            EyeSpacing = 0.33, EyeHeight = 0.21, EyeHalfWidth = 0.13, EyeOpening = 0.13, EyeRadius = 0.125,
            MouthHeight = -0.43, MouthHalfWidth = 0.19, NeckRadius = 0.38,
            Rings = 50, Segments = 84, EyeRings = 10, EyeSegments = 14,
        };
    }
}
