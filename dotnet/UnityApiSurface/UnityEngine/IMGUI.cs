using System;

namespace UnityEngine
{
    // Immediate-mode GUI: the editor draws with these; outside the engine they do nothing.
    public enum EventType
    {
        MouseDown = 0, MouseUp = 1, MouseMove = 2, MouseDrag = 3, KeyDown = 4, KeyUp = 5,
        ScrollWheel = 6, Repaint = 7, Layout = 8, DragUpdated = 9, DragPerform = 10,
        Ignore = 11, Used = 12,
    }

    public enum FocusType { Keyboard = 1, Passive = 2 }

    public sealed class Event
    {
        public static Event current { get; set; }
        public EventType type { get; set; }
        public Vector2 mousePosition { get; set; }
        public Vector2 delta { get; set; }
        public int button { get; set; }
        public bool alt { get; set; }
        public void Use() => type = EventType.Used;
    }

    public sealed class GUILayoutOption { internal GUILayoutOption() { } }

    public sealed class GUIStyle
    {
        public GUIStyle() { }

        static GUIStyle s_None;
        public static GUIStyle none => s_None ?? (s_None = new GUIStyle());
    }

    public static class GUILayout
    {
        public static bool Button(string text, params GUILayoutOption[] options) => false;
        public static GUILayoutOption Width(float width) => new GUILayoutOption();
        public static GUILayoutOption Height(float height) => new GUILayoutOption();
    }

    public static class GUILayoutUtility
    {
        public static Rect GetRect(float minWidth, float maxWidth, float minHeight, float maxHeight) =>
            new Rect(0, 0, minWidth, minHeight);
    }

    public static class GUIUtility
    {
        public static int GetControlID(FocusType focus) => 0;
    }
}
