using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using System.Threading;
using System.Threading.Tasks;
using ExpressionBasis.IO;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>Issue 7: hidden `.name.obj.hex.tmp` files stayed in the output folder forever after
    /// a kill. A signal handler deletes this process's temporaries (AtomicFile.DeleteOwnTemporaries);
    /// a later run deletes stale ones of its own naming (AtomicFile.RemoveStaleTemporaries) and never
    /// anything else, nor another run's write in progress.</summary>
    public class AtomicFileTemporaryTests
    {
        static readonly int Pid = Process.GetCurrentProcess().Id;
        static string PidHex => Pid.ToString("x8");

        static string[] Names(string folder) => Directory.GetFileSystemEntries(folder).Select(Path.GetFileName).OrderBy(n => n, StringComparer.Ordinal).ToArray();

        /// <summary>Creates <paramref name="name"/> in the folder, last written a minute ago (stale by age).</summary>
        static string Old(TempFolder temp, string name, double minutes = 1)
        {
            var path = temp.File(name);
            File.WriteAllText(path, "partial");
            File.SetLastWriteTimeUtc(path, DateTime.UtcNow.AddMinutes(-minutes));
            return path;
        }

        /// <summary>Runs a write whose content stops halfway until <paramref name="release"/> is set.</summary>
        static Task<Exception> BlockedWrite(string path, ManualResetEventSlim started, ManualResetEventSlim release, CancellationToken cancel = default) =>
            Task.Run(() =>
            {
                try
                {
                    AtomicFile.Write(path, w =>
                    {
                        w.Write(new string('x', 100000));
                        w.Flush();
                        started.Set();
                        release.Wait(TimeSpan.FromSeconds(30));
                        w.Write("the rest");
                    }, cancel);
                    return null;
                }
                catch (Exception e) { return e; }
            });

        [Test]
        public void ATemporaryIsNamedWithThePidAndSitsBesideTheOutput()
        {
            using (var temp = new TempFolder())
            {
                string[] during = null;
                AtomicFile.Write(temp.File("out.obj"), w => { w.Write("x"); during = Names(temp.Path); });
                Assert.That(during.Length, Is.EqualTo(1));
                Assert.That(during[0], Does.Match("^\\.out\\.obj\\." + PidHex + "[0-9a-f]{8}\\.tmp$"));
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { "out.obj" }));
            }
        }

        [Test]
        public void DeleteOwnTemporariesRemovesAWriteInProgressWhichThenFails()
        {
            using (var temp = new TempFolder())
            using (var started = new ManualResetEventSlim())
            using (var release = new ManualResetEventSlim())
            {
                File.WriteAllText(temp.File("out.obj"), "previous output\n");
                var write = BlockedWrite(temp.File("out.obj"), started, release);
                Assert.That(started.Wait(TimeSpan.FromSeconds(30)), Is.True);
                Assert.That(Names(temp.Path).Length, Is.EqualTo(2), "the output and its temporary");
                Assert.That(AtomicFile.DeleteOwnTemporaries(), Is.GreaterThanOrEqualTo(1));
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { "out.obj" }), "deleted while its write is still running");
                release.Set();
                Assert.That(write.Wait(TimeSpan.FromSeconds(30)), Is.True);
                Assert.That(write.Result, Is.InstanceOf<OperationCanceledException>());
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { "out.obj" }));
                Assert.That(File.ReadAllText(temp.File("out.obj")), Is.EqualTo("previous output\n"), "the previous output is untouched");
            }
        }

        [Test]
        public void WritesAfterDeleteOwnTemporariesWork()
        {
            using (var temp = new TempFolder())
            {
                AtomicFile.DeleteOwnTemporaries();
                AtomicFile.WriteAllText(temp.File("a.obj"), "a");
                AtomicFile.WriteBytes(temp.File("b.png"), new byte[] { 1, 2 });
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { "a.obj", "b.png" }));
            }
        }

        [Test]
        public void ACancelledTokenStopsAWriteBeforeItsRename()
        {
            using (var temp = new TempFolder())
            using (var started = new ManualResetEventSlim())
            using (var release = new ManualResetEventSlim())
            using (var cts = new CancellationTokenSource())
            {
                var write = BlockedWrite(temp.File("out.obj"), started, release, cts.Token);
                Assert.That(started.Wait(TimeSpan.FromSeconds(30)), Is.True);
                cts.Cancel();
                release.Set();
                Assert.That(write.Wait(TimeSpan.FromSeconds(30)), Is.True);
                Assert.That(write.Result, Is.InstanceOf<OperationCanceledException>());
                Assert.That(Names(temp.Path), Is.Empty);
                Assert.That(() => AtomicFile.WriteAllText(temp.File("late.obj"), "x", cts.Token), Throws.InstanceOf<OperationCanceledException>());
                Assert.That(() => AtomicFile.WriteBytes(temp.File("late.png"), new byte[1], cts.Token), Throws.InstanceOf<OperationCanceledException>());
                Assert.That(Names(temp.Path), Is.Empty, "no temporary is created once cancelled");
            }
        }

        [Test]
        public void DeletingWhileManyWritesRunLeavesOnlyWholeOutputs()
        {
            using (var temp = new TempFolder())
            using (var cts = new CancellationTokenSource())
            {
                var content = string.Concat(Enumerable.Repeat("v 1.25 2.5 3.75\n", 20000));
                var errors = new List<Exception>();
                var writers = Enumerable.Range(0, 4).Select(t => Task.Run(() =>
                {
                    for (int i = 0; i < 200; i++)
                    {
                        try { AtomicFile.WriteAllText(temp.File($"o{t}_{i}.obj"), content, cts.Token); }
                        catch (OperationCanceledException) { }
                        catch (Exception e) { lock (errors) errors.Add(e); }
                    }
                })).ToArray();
                // The signal handler's order: cancel, then delete what is in progress.
                var handler = Task.Run(() =>
                {
                    var clock = Stopwatch.StartNew();
                    while (Directory.GetFiles(temp.Path).Length < 12 && clock.Elapsed < TimeSpan.FromSeconds(60)) Thread.Sleep(1);
                    cts.Cancel();
                    AtomicFile.DeleteOwnTemporaries();
                });
                Assert.That(Task.WaitAll(writers.Concat(new[] { handler }).ToArray(), TimeSpan.FromSeconds(120)), Is.True);
                Assert.That(errors, Is.Empty, string.Join("\n", errors));
                foreach (var name in Names(temp.Path))
                {
                    Assert.That(name, Does.Match("^o[0-9]_[0-9]+\\.obj$"), "no temporary is left");
                    Assert.That(File.ReadAllText(temp.File(name)), Is.EqualTo(content), name + " is whole");
                }
            }
        }

        [Test]
        public void StaleTemporariesOfTheOutputsAreRemoved()
        {
            using (var temp = new TempFolder())
            {
                Old(temp, ".anger.obj.1234abcd.tmp");                    // the naming before issue 7
                Old(temp, ".anger.obj.7ffffff0" + "89abcdef.tmp");       // a process id that is not running
                Old(temp, ".fear.obj." + PidHex + "00000001.tmp");        // this process, no write in progress
                Old(temp, ".report.json.0000000a12345678.tmp", 60 * 24 * 2); // two days old: an id since reused
                File.WriteAllText(temp.File("anger.obj"), "output");
                int removed = AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "anger.obj", "fear.obj", "report.json" });
                Assert.That(removed, Is.EqualTo(4));
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { "anger.obj" }));
            }
        }

        [Test]
        public void NothingButOurOwnNamingIsTouched()
        {
            using (var temp = new TempFolder())
            {
                var keep = new[]
                {
                    ".other.obj.1234abcd.tmp",        // not an output about to be written
                    "anger.obj.1234abcd.tmp",         // no leading dot
                    ".anger.obj.1234abcd.tmp.bak",
                    ".anger.obj.1234ABCD.tmp",        // we write lowercase hex
                    ".anger.obj.1234abc.tmp",         // 7 digits
                    ".anger.obj.1234abcd1.tmp",       // 9 digits
                    ".anger.obj.xyz12345.tmp",
                    ".anger.obj.tmp",
                    ".anger.obj..1234abcd.tmp",
                    ".Anger.obj.1234abcd.tmp",        // another name, for us
                    ".anger.obj1234abcd.tmp",
                    "anger.obj",
                    ".expression-basis-probe-1234",
                };
                foreach (var name in keep) Old(temp, name, 60);
                Directory.CreateDirectory(temp.File(".anger.obj.abcdef01.tmp"));  // a folder, not a file
                Assert.That(AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "anger.obj" }), Is.EqualTo(0));
                Assert.That(Names(temp.Path), Is.EqualTo(keep.Concat(new[] { ".anger.obj.abcdef01.tmp" }).OrderBy(n => n, StringComparer.Ordinal).ToArray()));
            }
        }

        [Test]
        public void FreshTemporariesAndThoseOfLiveWritersAreKept()
        {
            using (var temp = new TempFolder())
            {
                // Just written: may be another run between creating and locking it.
                File.WriteAllText(temp.File(".a.obj.1234abcd.tmp"), "x");
                // A live process's (not ours): another run on this machine.
                var other = Process.GetProcesses().Select(p => p.Id).First(id => id != Pid && id > 0);
                Old(temp, ".a.obj." + other.ToString("x8") + "00000002.tmp");
                Assert.That(AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "a.obj" }), Is.EqualTo(0));
                Assert.That(Names(temp.Path).Length, Is.EqualTo(2));
            }
        }

        [Test]
        public void ATemporaryHeldOpenByAWriterIsKept()
        {
            using (var temp = new TempFolder())
            {
                // Another process writing (its pid unknown to us, and its file made to look old):
                // it holds the file open as AtomicFile's writer does.
                var path = Old(temp, ".a.obj.0badf00d.tmp");
                var share = System.Runtime.InteropServices.RuntimeInformation.IsOSPlatform(System.Runtime.InteropServices.OSPlatform.Windows) ? FileShare.Delete : FileShare.None;
                using (var writer = new FileStream(path, FileMode.Open, FileAccess.Write, share))
                {
                    File.SetLastWriteTimeUtc(path, DateTime.UtcNow.AddMinutes(-5));
                    Assert.That(AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "a.obj" }), Is.EqualTo(0));
                    Assert.That(File.Exists(path), Is.True);
                }
                Assert.That(AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "a.obj" }), Is.EqualTo(1), "once closed it is stale");
            }
        }

        [Test]
        public void OurOwnWriteInProgressIsKeptEvenWhenItLooksOld()
        {
            using (var temp = new TempFolder())
            {
                int removed = -1;
                AtomicFile.Write(temp.File("a.obj"), w =>
                {
                    w.Write("x");
                    w.Flush();
                    var mine = Directory.GetFiles(temp.Path, ".a.obj.*.tmp").Single();
                    File.SetLastWriteTimeUtc(mine, DateTime.UtcNow.AddDays(-3));
                    removed = AtomicFile.RemoveStaleTemporaries(temp.Path, new[] { "a.obj" });
                });
                Assert.That(removed, Is.EqualTo(0));
                Assert.That(File.ReadAllText(temp.File("a.obj")), Is.EqualTo("x"));
            }
        }

        [Test]
        public void OutputPathsInSeveralFoldersAreHandled()
        {
            using (var temp = new TempFolder())
            {
                Directory.CreateDirectory(temp.File("out"));
                Old(temp, Path.Combine("out", ".x.obj.1234abcd.tmp"));
                Old(temp, ".report.json.1234abcd.tmp");
                Old(temp, ".x.obj.1234abcd.tmp");   // x.obj is written in out/, not here
                int removed = AtomicFile.RemoveStaleTemporaries(new[] { temp.File(Path.Combine("out", "x.obj")), temp.File("report.json"), null });
                Assert.That(removed, Is.EqualTo(2));
                Assert.That(Names(temp.Path), Is.EqualTo(new[] { ".x.obj.1234abcd.tmp", "out" }));
                Assert.That(Names(temp.File("out")), Is.Empty);
                Assert.That(AtomicFile.RemoveStaleTemporaries(temp.File("missing"), new[] { "x.obj" }), Is.EqualTo(0));
            }
        }
    }
}
