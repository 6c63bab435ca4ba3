using System;
using System.Collections.Generic;
using System.IO;
using NUnit.Framework;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The window's run holds assembly reloads off and always lets them go exactly once;
    /// the OBJ outputs are imported in one batch that is always closed.</summary>
    public class WindowRunTests : SampleFolderTests
    {
        int _locks;
        int _unlocks;

        [SetUp]
        public void ResetCounts() { _locks = 0; _unlocks = 0; }

        WindowRun Start(Func<TransferRunner> start) => WindowRun.Start(start, () => _locks++, () => _unlocks++);

        [Test]
        public void ReloadsAreLockedDuringARunAndUnlockedOnceWhenItIsCollected()
        {
            var run = Start(() => TransferRunner.Start(Request()));
            Assert.That((_locks, _unlocks), Is.EqualTo((1, 0)));
            Assert.That(run.HoldsReloads, Is.True);
            try { run.Runner.Task.Wait(); } catch (AggregateException) { }
            Assert.That(_unlocks, Is.EqualTo(0), "still locked until the window collects the result");
            var outcome = run.Finish();
            Assert.That(outcome.Result.Shapes, Is.Not.Empty);
            Assert.That((_locks, _unlocks), Is.EqualTo((1, 1)));
            run.Abandon();
            Assert.That(_unlocks, Is.EqualTo(1), "never unlocked twice");
        }

        [Test]
        public void AFailedRunUnlocksToo()
        {
            var q = Request();
            q.SourceNeutralFile = Path.Combine(_dir, "missing.obj");
            var run = Start(() => TransferRunner.Start(q));
            try { run.Runner.Task.Wait(); } catch (AggregateException) { }
            Assert.That(() => run.Finish(), Throws.InstanceOf<AggregateException>());
            Assert.That((_locks, _unlocks), Is.EqualTo((1, 1)));
        }

        [Test]
        public void ClosingTheWindowCancelsAndUnlocksAtOnce()
        {
            var run = Start(() => TransferRunner.Start(Request()));
            run.Abandon();
            Assert.That((_locks, _unlocks), Is.EqualTo((1, 1)));
            Assert.That(run.HoldsReloads, Is.False);
            try { run.Runner.Task.Wait(); } catch (AggregateException) { }
            try { run.Finish(); } catch (AggregateException) { }
            Assert.That(_unlocks, Is.EqualTo(1), "collecting afterwards does not unlock again");
        }

        [Test]
        public void ARunThatCannotStartUnlocksAndThrows()
        {
            Assert.That(() => Start(() => throw new InvalidOperationException("no")), Throws.InvalidOperationException);
            Assert.That((_locks, _unlocks), Is.EqualTo((1, 1)));
        }

        [Test]
        public void ObjOutputsAreImportedInOneBatchThatIsAlwaysClosed()
        {
            var calls = new List<string>();
            OutputWriter.ImportTogether(new[] { "Assets/a.obj", "Assets/b.obj" }, () => calls.Add("start"), p => calls.Add(p), () => calls.Add("stop"));
            Assert.That(calls, Is.EqualTo(new[] { "start", "Assets/a.obj", "Assets/b.obj", "stop" }));

            calls.Clear();
            Assert.That(() => OutputWriter.ImportTogether(new[] { "Assets/a.obj" }, () => calls.Add("start"), p => throw new IOException("bad"), () => calls.Add("stop")),
                Throws.InstanceOf<IOException>());
            Assert.That(calls, Is.EqualTo(new[] { "start", "stop" }), "StopAssetEditing even when an import throws");

            calls.Clear();
            OutputWriter.ImportTogether(new string[0], () => calls.Add("start"), p => calls.Add(p), () => calls.Add("stop"));
            Assert.That(calls, Is.Empty, "nothing to import: no batch");
        }
    }
}
