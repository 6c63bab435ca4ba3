using System;

namespace UnityEngine
{
    /// <summary>Surface of ScriptableObject: CreateInstance constructs and calls OnEnable, as the engine does.</summary>
    public class ScriptableObject : Object
    {
        public static T CreateInstance<T>() where T : ScriptableObject
        {
            var o = (T)Activator.CreateInstance(typeof(T), true);
            MessageInvoker.Send(o, "OnEnable");
            return o;
        }
    }

    /// <summary>Unity calls messages (OnEnable, Update, ...) by reflection; the surface does the same.</summary>
    internal static class MessageInvoker
    {
        public static void Send(object target, string message)
        {
            var m = target.GetType().GetMethod(message, System.Reflection.BindingFlags.Instance |
                System.Reflection.BindingFlags.Public | System.Reflection.BindingFlags.NonPublic, null, Type.EmptyTypes, null);
            m?.Invoke(target, null);
        }
    }
}
