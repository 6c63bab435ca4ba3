using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;

namespace ExpressionBasis.Samples
{
    /// <summary>
    /// The sample face's expressions: sixteen single motions with ARKit names (L is the
    /// character's left, +x) and the six basic emotions as weighted sums of them, as an animator
    /// would mix blendshapes.
    /// </summary>
    public static class SampleFaceExpressions
    {
        const int Left = 1, Right = -1;

        static readonly (string name, Func<SampleFaceMesh, Vec3[]> motion)[] Motions =
        {
            ("jawOpen", SampleFaceMuscles.JawOpen),
            ("mouthSmile_L", m => SampleFaceMuscles.Smile(m, Left)),
            ("mouthSmile_R", m => SampleFaceMuscles.Smile(m, Right)),
            ("mouthFrown_L", m => SampleFaceMuscles.Frown(m, Left)),
            ("mouthFrown_R", m => SampleFaceMuscles.Frown(m, Right)),
            ("eyeBlink_L", m => SampleFaceMuscles.Lids(m, Left, 0.8, 0.2)),
            ("eyeBlink_R", m => SampleFaceMuscles.Lids(m, Right, 0.8, 0.2)),
            ("eyeWide_L", m => SampleFaceMuscles.Lids(m, Left, -0.35, -0.1)),
            ("eyeWide_R", m => SampleFaceMuscles.Lids(m, Right, -0.35, -0.1)),
            ("browInnerUp", SampleFaceMuscles.BrowInnerUp),
            ("browDown_L", m => SampleFaceMuscles.BrowDown(m, Left)),
            ("browDown_R", m => SampleFaceMuscles.BrowDown(m, Right)),
            ("browOuterUp_L", m => SampleFaceMuscles.BrowOuterUp(m, Left)),
            ("browOuterUp_R", m => SampleFaceMuscles.BrowOuterUp(m, Right)),
            ("mouthPucker", SampleFaceMuscles.Pucker),
            ("cheekPuff", SampleFaceMuscles.CheekPuff),
            ("noseSneer_L", m => SampleFaceMuscles.NoseSneer(m, Left)),
            ("noseSneer_R", m => SampleFaceMuscles.NoseSneer(m, Right)),
        };

        /// <summary>The six basic emotions (the names the paper uses) as mixes of the motions.</summary>
        static readonly (string name, (string motion, double weight)[] mix)[] Emotions =
        {
            ("happiness", new[] { ("mouthSmile_L", 1.0), ("mouthSmile_R", 1.0), ("eyeBlink_L", 0.15), ("eyeBlink_R", 0.15), ("jawOpen", 0.12) }),
            ("sadness", new[] { ("browInnerUp", 1.0), ("mouthFrown_L", 0.9), ("mouthFrown_R", 0.9), ("eyeBlink_L", 0.25), ("eyeBlink_R", 0.25) }),
            ("anger", new[] { ("browDown_L", 1.0), ("browDown_R", 1.0), ("mouthPucker", 0.3), ("mouthFrown_L", 0.4), ("mouthFrown_R", 0.4), ("noseSneer_L", 0.4), ("noseSneer_R", 0.4) }),
            ("surprise", new[] { ("browInnerUp", 1.0), ("browOuterUp_L", 1.0), ("browOuterUp_R", 1.0), ("eyeWide_L", 1.0), ("eyeWide_R", 1.0), ("jawOpen", 0.75) }),
            ("disgust", new[] { ("noseSneer_L", 1.0), ("noseSneer_R", 1.0), ("browDown_L", 0.5), ("browDown_R", 0.5), ("mouthFrown_L", 0.5), ("mouthFrown_R", 0.5), ("eyeBlink_L", 0.2), ("eyeBlink_R", 0.2) }),
            ("fear", new[] { ("browInnerUp", 1.0), ("browOuterUp_L", 0.5), ("browOuterUp_R", 0.5), ("eyeWide_L", 1.0), ("eyeWide_R", 1.0), ("jawOpen", 0.3), ("mouthFrown_L", 0.6), ("mouthFrown_R", 0.6) }),
        };

        public static IReadOnlyList<string> MotionNames => Motions.Select(m => m.name).ToArray();
        public static IReadOnlyList<string> EmotionNames => Emotions.Select(e => e.name).ToArray();
        public static IReadOnlyList<string> Names => MotionNames.Concat(EmotionNames).ToArray();

        /// <summary>Each vertex's displacement from the neutral in the named expression.</summary>
        public static Vec3[] Displacement(SampleFaceMesh m, string name)
        {
            foreach (var (n, motion) in Motions)
                if (n == name) return motion(m);
            foreach (var (n, mix) in Emotions)
            {
                if (n != name) continue;
                var sum = new Vec3[m.Vertices.Count];
                foreach (var (motion, weight) in mix)
                {
                    var d = Displacement(m, motion);
                    for (int i = 0; i < sum.Length; i++) sum[i] += weight * d[i];
                }
                return sum;
            }
            throw new ArgumentException("unknown sample expression " + name);
        }
    }
}
