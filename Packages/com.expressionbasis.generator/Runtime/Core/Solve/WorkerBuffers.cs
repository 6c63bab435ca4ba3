using System.Collections.Generic;

namespace ExpressionBasis.Solve
{
    /// <summary>
    /// Scratch arrays for a parallel loop's bodies: each body takes one, uses it and gives it back,
    /// so the loop allocates as many as run at once (its bound), however many shapes it has and
    /// however often the runtime replaces its worker tasks (a Parallel.For localInit runs once
    /// per task, and a loaded machine gets more of those).
    /// </summary>
    internal sealed class WorkerBuffers<T>
    {
        readonly int _length;
        readonly Stack<T[]> _free = new Stack<T[]>();

        public WorkerBuffers(int length) { _length = length; }

        public T[] Rent()
        {
            lock (_free) if (_free.Count > 0) return _free.Pop();
            return new T[_length];
        }

        public void Return(T[] buffer)
        {
            lock (_free) _free.Push(buffer);
        }
    }
}
