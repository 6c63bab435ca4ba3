using System;
using UnityEditor;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// One Generate of the window: the <see cref="TransferRunner"/> on its worker thread, with
    /// Unity's assembly reloads held off while it runs (EditorApplication.LockReloadAssemblies;
    /// a reload, after a script edit say, would abort the thread and lose the run). The lock is
    /// released exactly once, whatever happens: when <see cref="Finish"/> collects the result
    /// (done, failed or cancelled from the progress bar), when the window closes
    /// (<see cref="Abandon"/>), or at once when the run cannot start. Unity counts the locks, so
    /// a second unlock would release someone else's.
    /// </summary>
    public sealed class WindowRun
    {
        readonly Action _unlockReloads;
        bool _holdsReloads;

        public TransferRunner Runner { get; }

        /// <summary>Whether this run still holds assembly reloads off.</summary>
        public bool HoldsReloads => _holdsReloads;

        public bool IsCompleted => Runner.Task.IsCompleted;

        WindowRun(TransferRunner runner, Action unlockReloads)
        {
            Runner = runner;
            _unlockReloads = unlockReloads;
            _holdsReloads = true;
        }

        /// <summary>Starts <paramref name="request"/>: first, here on the main thread, its output
        /// folder is made through the AssetDatabase (<see cref="OutputWriter.EnsureFolder"/>), so
        /// that the worker's OBJ files go into a folder Unity has imported (were the worker to make
        /// it with Directory.CreateDirectory, AssetDatabase.IsValidFolder would say false and
        /// CreateFolder would make "… 1" beside it).</summary>
        public static WindowRun Start(TransferRequest request)
        {
            if (!string.IsNullOrEmpty(request.OutputFolder)) OutputWriter.EnsureFolder(request.OutputFolder);
            return Start(() => TransferRunner.Start(request), EditorApplication.LockReloadAssemblies, EditorApplication.UnlockReloadAssemblies);
        }

        /// <summary>Locks reloads, then starts; when <paramref name="start"/> throws, unlocks and
        /// lets the exception pass.</summary>
        public static WindowRun Start(Func<TransferRunner> start, Action lockReloads, Action unlockReloads)
        {
            lockReloads();
            try
            {
                return new WindowRun(start(), unlockReloads);
            }
            catch
            {
                unlockReloads();
                throw;
            }
        }

        /// <summary>Asks the worker to stop (the progress bar's Cancel); the run then completes and
        /// <see cref="Finish"/> releases the lock.</summary>
        public void Cancel() => Runner.Cancel();

        /// <summary>The window is going away: stop the worker and release the lock now, since no
        /// one will call <see cref="Finish"/>.</summary>
        public void Abandon()
        {
            try { Runner.Cancel(); }
            finally { Release(); }
        }

        /// <summary>The run's outcome, once <see cref="IsCompleted"/>; throws what the run threw
        /// (wrapped as Task.Result wraps it). The lock is released either way.</summary>
        public TransferOutcome Finish()
        {
            try
            {
                return Runner.Task.Result;
            }
            finally
            {
                Release();
            }
        }

        void Release()
        {
            if (!_holdsReloads) return;
            _holdsReloads = false;
            _unlockReloads();
        }
    }
}
