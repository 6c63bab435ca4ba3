using System;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>Orbit and zoom around a framed point: drag turns, the wheel zooms.</summary>
    public sealed class OrbitCamera
    {
        public float Yaw = 180f;   // OBJ faces look down +z; Unity's mirror keeps that, so look back at them
        public float Pitch = 5f;
        public float Distance = 3f;
        public Vector3 Center = Vector3.zero;

        /// <summary>Fits a sphere of <paramref name="radius"/> in a vertical field of view of <paramref name="fovDegrees"/>.</summary>
        public void Frame(Vector3 center, float radius, float fovDegrees)
        {
            Center = center;
            Distance = 1.15f * radius / (float)Math.Sin(fovDegrees * Math.PI / 360.0);
        }

        public void Drag(Vector2 delta)
        {
            Yaw += delta.x * 0.5f;
            Pitch = Math.Max(-89f, Math.Min(89f, Pitch + delta.y * 0.5f));
        }

        public void Zoom(float wheel) => Distance = Math.Max(1e-3f, Distance * (1f + 0.05f * wheel));

        public Quaternion Rotation => Quaternion.Euler(Pitch, Yaw, 0f);

        public Vector3 Position => Center + Rotation * new Vector3(0f, 0f, -Distance);
    }
}
