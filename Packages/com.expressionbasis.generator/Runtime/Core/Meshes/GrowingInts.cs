using System;

namespace ExpressionBasis.Meshes
{
    /// <summary>A list of ints whose array the reader's checks read in place (List&lt;int&gt; hides
    /// its array on netstandard2.1): a source expression's faces are checked, never copied out.</summary>
    internal sealed class GrowingInts
    {
        public int[] Items;
        public int Count;

        public GrowingInts(int capacity) { Items = new int[Math.Max(1, capacity)]; }

        public void Reserve(int capacity)
        {
            if (capacity > Items.Length) Array.Resize(ref Items, capacity);
        }

        public void Add(int value)
        {
            if (Count == Items.Length) Array.Resize(ref Items, 2 * Items.Length);
            Items[Count++] = value;
        }

        public void Clear() => Count = 0;

        public int[] ToArray()
        {
            var a = new int[Count];
            Array.Copy(Items, a, Count);
            return a;
        }
    }
}
