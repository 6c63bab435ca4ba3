using System.Collections.Generic;

namespace ExpressionBasis.Meshes
{
    /// <summary>
    /// Byte buffers (and mesh builders) shared by the reads of one run: a file takes one, reads into it and gives it
    /// back, so the run holds at most as many as it reads files at once (its parallel loop's
    /// bound), not one per thread the pool ever started, and the ICT head's 59 files do not each
    /// allocate a 2.5 MB array. Safe to use from any thread.
    /// </summary>
    internal sealed class ReadBuffers
    {
        readonly Stack<byte[]> _free = new Stack<byte[]>();

        /// <summary>A buffer of at least <paramref name="length"/> bytes.</summary>
        public byte[] Rent(int length)
        {
            lock (_free)
            {
                while (_free.Count > 0)
                {
                    var b = _free.Pop();
                    if (b.Length >= length) return b;
                    // Too small: dropped, so the pool never holds more than its peak of buffers in use.
                }
            }
            // Room to spare, so that files of slightly different sizes share a buffer.
            return new byte[System.Math.Max(1, length + length / 8)];
        }

        public void Return(byte[] buffer)
        {
            lock (_free) _free.Push(buffer);
        }

        readonly Stack<ObjMeshBuilder> _builders = new Stack<ObjMeshBuilder>();

        /// <summary>A builder whose lists have room from earlier files (one per file read at once).</summary>
        public ObjMeshBuilder RentBuilder(int statements)
        {
            lock (_builders) if (_builders.Count > 0) return _builders.Pop();
            return new ObjMeshBuilder("", statements);
        }

        public void Return(ObjMeshBuilder builder)
        {
            lock (_builders) _builders.Push(builder);
        }
    }
}
