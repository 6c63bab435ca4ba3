using System;

namespace UnityEngine
{
    /// <summary>Surface of UnityEngine.Vector2.</summary>
    [Serializable]
    public struct Vector2
    {
        public float x;
        public float y;

        public Vector2(float x, float y) { this.x = x; this.y = y; }

        public static Vector2 zero => new Vector2(0, 0);
    }
}
