using System.Collections.Generic;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>What a vertex of the sample face is: the expressions move vertices by these
    /// attributes of the neutral (never by searching positions), so every face built with the same
    /// tessellation deforms the same way.</summary>
    public enum SampleFacePart { Skin, Eyeball, MouthInside }

    public sealed class SampleFaceVertex
    {
        public Vec3 Position;
        public SampleFacePart Part;
        /// <summary>Face coordinates of the vertex (for the inside of the mouth: those of the lip
        /// vertex it was extruded from).</summary>
        public double U, V;
        /// <summary>Skin: the unit direction the grid gave the vertex before the features were
        /// added; the same point of the face has the same direction in every tessellation.</summary>
        public Vec3 Direction;
        /// <summary>Skin: ring and signed segment (0 at the middle of the face); −1 elsewhere.</summary>
        public int Ring = -1, Column;
        /// <summary>Skin below the mouth's slit within its width, or the lower half of the inside of the mouth.</summary>
        public bool BelowMouth;
        /// <summary>Inside of the mouth: 0 at the lips, 1 at the back.</summary>
        public double Depth;
        /// <summary>Eyeball: +1 the character's left (+x), −1 the right.</summary>
        public int Side;
    }

    /// <summary>A slit cut between two rings of the head grid (an eye's opening or the mouth):
    /// the quads between ring <see cref="Ring"/> and the next, segments <see cref="First"/> to
    /// <see cref="Last"/>, are left out.</summary>
    public sealed class SampleFaceSlit
    {
        public int Ring, First, Last;
        /// <summary>Centre and half width in u.</summary>
        public double CenterU, HalfWidth;

        /// <summary>0 at the slit's corners and beyond, 1 in its middle: the opening's profile.</summary>
        public double Profile(double u)
        {
            double t = (u - (CenterU - HalfWidth)) / (2 * HalfWidth);
            if (t <= 0 || t >= 1) return 0;
            return System.Math.Pow(System.Math.Sin(System.Math.PI * t), 0.7);
        }

        public bool Cuts(int ring, int column) => ring == Ring && column >= First && column < Last;
    }

    /// <summary>The sample face while it is built, and what the expressions need to know of it.</summary>
    public sealed class SampleFaceMesh
    {
        public readonly SampleFaceProportions Proportions;
        public readonly List<SampleFaceVertex> Vertices = new List<SampleFaceVertex>();
        public readonly List<int[]> Faces = new List<int[]>();
        public readonly List<double> TexCoords = new List<double>();
        public readonly List<int[]> FaceTexCoords = new List<int[]>();
        /// <summary>The eyes' openings (index 0 the right eye, 1 the left) and the mouth.</summary>
        public readonly SampleFaceSlit[] Eyes = new SampleFaceSlit[2];
        public SampleFaceSlit Mouth;
        /// <summary>Eyeball centres (index 0 right, 1 left).</summary>
        public readonly Vec3[] EyeCenters = new Vec3[2];
        /// <summary>First vertex of each eyeball, and of the inside of the mouth.</summary>
        public readonly int[] EyeballFirst = new int[2];
        public int MouthInsideFirst;

        public SampleFaceMesh(SampleFaceProportions proportions) { Proportions = proportions; }

        /// <summary>Index of the skin vertex at ring r (1…Rings) and signed segment c; ring 0 is the crown's single vertex.</summary>
        public int Skin(int r, int c)
        {
            if (r == 0) return 0;
            int s = ((c % Proportions.Segments) + Proportions.Segments) % Proportions.Segments;
            return 1 + (r - 1) * Proportions.Segments + s;
        }

        public static int EyeIndex(int side) => side < 0 ? 0 : 1;
    }
}
