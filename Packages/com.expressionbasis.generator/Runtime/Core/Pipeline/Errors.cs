using System;

namespace ExpressionBasis.Pipeline
{
    /// <summary>Exit codes of the command line (and of the Unity batch-mode entry point).</summary>
    public static class ExitCode
    {
        public const int Success = 0;
        public const int Failure = 1;
        public const int Usage = 2;
        public const int BadInput = 3;
        /// <summary>Cancelled (Ctrl-C: 128 + SIGINT, as shells report it).</summary>
        public const int Cancelled = 130;
        /// <summary>Stopped by SIGTERM (128 + 15).</summary>
        public const int Terminated = 143;
    }

    /// <summary>The command line was wrong: exit code 2.</summary>
    public sealed class UsageException : Exception
    {
        public UsageException(string message) : base(message) { }
    }

    /// <summary>An input file is unusable (beyond OBJ syntax, which is <see cref="Meshes.ObjFormatException"/>):
    /// exit code 3. The message names the file.</summary>
    public sealed class InputException : Exception
    {
        public InputException(string message) : base(message) { }
    }
}
