using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Pipeline;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>Generate computes the correspondence once per (source, target, markers, options)
    /// and reuses it from the cache folder (in Unity: Library/ExpressionBasis/Maps).</summary>
    public class CorrespondenceCacheTests : SampleFolderTests
    {
        string _cacheDir;

        [SetUp]
        public void WriteTargets()
        {
            _cacheDir = Path.Combine(_dir, "Library", "ExpressionBasis", "Maps");
            var target = SampleHead.Neutral(DifferentTopologyRunnerTests.Other, "other_neutral");
            AtomicFile.WriteAllText(Path.Combine(_dir, "other_neutral.obj"), MeshToString.Write(target, target.Positions));
            // The same topology, slightly moved: a re-sculpted target (same fingerprint, other fit).
            var moved = target.Positions.Select(p => new Vec3(1.02 * p.X, p.Y + 0.01, p.Z)).ToArray();
            AtomicFile.WriteAllText(Path.Combine(_dir, "other_moved.obj"), MeshToString.Write(target, moved));
        }

        TransferRequest Request(string target, MarkerSet markers, bool cached = true)
        {
            var request = base.Request(target, markers);
            request.CorrespondenceCache = cached ? new CorrespondenceCache(_cacheDir) : null;
            return request;
        }

        static MarkerSet Markers() => DifferentTopologyRunnerTests.GridMarkers().ToMarkerSet();

        /// <summary>Runs the transfer; <paramref name="rounds"/> counts the correspondence rounds
        /// reported, i.e. whether the correspondence was computed (6) or not (0).</summary>
        static TransferOutcome Run(TransferRequest q, out int rounds, List<string> phases = null)
        {
            int n = 0;
            var runner = new TransferRunner();
            runner.Progress = (phase, f) =>
            {
                if (phase.StartsWith("correspondence: round", StringComparison.Ordinal)) Interlocked.Increment(ref n);
                if (phases != null) lock (phases) phases.Add(phase);
            };
            var outcome = runner.Run(q, CancellationToken.None);
            rounds = n;
            return outcome;
        }

        string[] CacheFiles() => Directory.Exists(_cacheDir) ? Directory.GetFiles(_cacheDir) : new string[0];

        static void AssertSameShapes(TransferOutcome a, TransferOutcome b, string what)
        {
            Assert.That(b.Result.Shapes.Length, Is.EqualTo(a.Result.Shapes.Length), what);
            for (int s = 0; s < a.Result.Shapes.Length; s++)
                Assert.That(b.Result.Shapes[s], Is.EqualTo(a.Result.Shapes[s]), $"{what}: shape {s}, bit for bit");
        }

        [Test]
        public void SecondRunReusesTheMapAndGivesIdenticalOutputs()
        {
            var uncached = Run(Request("other_neutral", Markers(), cached: false), out int rounds0);
            Assert.That(rounds0, Is.EqualTo(6), "without a cache the correspondence is computed");
            Assert.That(uncached.CorrespondenceReused, Is.False);
            Assert.That(uncached.CorrespondenceNote, Does.Contain("not cached"));
            Assert.That(CacheFiles(), Is.Empty);

            var q1 = Request("other_neutral", Markers());
            q1.ObjOutputFiles = q1.ShapeNames.Select(n => Path.Combine(_dir, "out1", n + ".obj")).ToList();
            var phases1 = new List<string>();
            var first = Run(q1, out int rounds1, phases1);
            Assert.That(rounds1, Is.EqualTo(6), "first run: computed");
            Assert.That(first.CorrespondenceReused, Is.False);
            Assert.That(phases1, Has.Some.EqualTo("correspondence computed and cached"));
            Assert.That(first.CorrespondenceNote, Does.StartWith("Correspondence computed from 60 markers and cached"));
            Assert.That(CacheFiles(), Has.Length.EqualTo(1), "one map file, no temporary left");
            Assert.That(first.CorrespondenceCacheFile, Is.SamePath(CacheFiles()[0]));
            Assert.That(Path.GetFileName(first.CorrespondenceCacheFile), Does.Match("^[0-9a-f]{64}\\.json$"));

            var q2 = Request("other_neutral", Markers());
            q2.ObjOutputFiles = q2.ShapeNames.Select(n => Path.Combine(_dir, "out2", n + ".obj")).ToList();
            var phases2 = new List<string>();
            var second = Run(q2, out int rounds2, phases2);
            Assert.That(rounds2, Is.Zero, "second run: the correspondence is not computed again");
            Assert.That(second.CorrespondenceReused, Is.True);
            Assert.That(phases2, Has.Some.StartsWith("correspondence reused from the cache"));
            Assert.That(second.CorrespondenceNote, Does.StartWith("Correspondence reused from the cache"));
            Assert.That(second.Correspondence.Map.Source, Is.EqualTo(first.Correspondence.Map.Source));
            Assert.That(second.Correspondence.Map.Target, Is.EqualTo(first.Correspondence.Map.Target));

            AssertSameShapes(uncached, first, "computed with the cache vs without");
            AssertSameShapes(uncached, second, "reused from the cache vs computed without");
            for (int i = 0; i < q1.ObjOutputFiles.Count; i++)
                Assert.That(File.ReadAllText(q2.ObjOutputFiles[i]), Is.EqualTo(File.ReadAllText(q1.ObjOutputFiles[i])), q1.ShapeNames[i] + ".obj");
        }

        [Test]
        public void ChangingAMarkerOrTheTargetComputesAgain()
        {
            Run(Request("other_neutral", Markers()), out int rounds);
            Assert.That(rounds, Is.EqualTo(6));

            // One marker moved by one target vertex.
            var changed = Markers();
            var p = changed.Pairs[10];
            changed.Pairs[10] = new MarkerPair(p.Source, p.Target + 1, p.Name);
            var o = Run(Request("other_neutral", changed), out rounds);
            Assert.That(rounds, Is.EqualTo(6), "a changed marker is another correspondence");
            Assert.That(o.CorrespondenceReused, Is.False);
            Assert.That(CacheFiles(), Has.Length.EqualTo(2));

            // The target with the same topology (same fingerprint) but moved vertices.
            o = Run(Request("other_moved", Markers()), out rounds);
            Assert.That(rounds, Is.EqualTo(6), "a moved target is another correspondence");
            Assert.That(o.CorrespondenceReused, Is.False);
            Assert.That(CacheFiles(), Has.Length.EqualTo(3));

            // Back to the first inputs: reused.
            o = Run(Request("other_neutral", Markers()), out rounds);
            Assert.That(rounds, Is.Zero);
            Assert.That(o.CorrespondenceReused, Is.True);
        }

        [Test]
        public void KeyCoversMeshesMarkersAndOptions()
        {
            var s = ObjMesh.Read(Path.Combine(_dir, "source_neutral.obj"));
            var t = ObjMesh.Read(Path.Combine(_dir, "other_neutral.obj"));
            var m = Markers();
            string key = CorrespondenceCache.Key(s.Positions, s.Triangles, t.Positions, t.Triangles, m, new CorrespondenceOptions());
            Assert.That(CorrespondenceCache.Key(s.Positions, s.Triangles, t.Positions, t.Triangles, Markers(), null), Is.EqualTo(key), "deterministic; null is the defaults");
            Assert.That(CorrespondenceCache.Key(s.Positions, s.Triangles, t.Positions, t.Triangles, m, new CorrespondenceOptions { Align = false }), Is.Not.EqualTo(key), "alignment option");
            Assert.That(CorrespondenceCache.Key(s.Positions, s.Triangles, t.Positions, t.Triangles, m, new CorrespondenceOptions { MaxDistance = 0.04 }), Is.Not.EqualTo(key), "other options");
            Assert.That(CorrespondenceCache.Key(t.Positions, t.Triangles, s.Positions, s.Triangles, m, null), Is.Not.EqualTo(key), "source and target swapped");
            var moved = (Vec3[])t.Positions.Clone();
            moved[7] = moved[7] + new Vec3(0, 1e-9, 0);
            Assert.That(CorrespondenceCache.Key(s.Positions, s.Triangles, moved, t.Triangles, m, null), Is.Not.EqualTo(key), "one target vertex moved");
            var fewer = new MarkerSet(m.Pairs.Take(m.Pairs.Count - 1));
            Assert.That(CorrespondenceCache.Key(s.Positions, s.Triangles, t.Positions, t.Triangles, fewer, null), Is.Not.EqualTo(key), "a marker removed");
        }

        [Test]
        public void CorruptOrStaleCacheFileIsRecomputedSilently()
        {
            var first = Run(Request("other_neutral", Markers()), out _);
            string file = first.CorrespondenceCacheFile;
            string good = File.ReadAllText(file);

            foreach (var (what, text, problem) in new[]
            {
                ("not JSON", "{ \"format\": \"expression-basis-map\", \"vers", "not valid JSON"),
                ("empty", "", "not valid JSON"),
                ("another format version", good.Replace("\"version\": 1", "\"version\": 99"), "version 99"),
                ("made for another target", good.Replace(first.Correspondence.Target.HashHex, "0123456789abcdef"), "was made for a target"),
                ("a triangle index out of range", good.Insert(good.IndexOf('[', good.IndexOf("\"pairs\"", StringComparison.Ordinal)) + 1, "999999, "), "not an index below"),
                ("a weight too many", good.Insert(good.IndexOf('[', good.IndexOf("\"weight\"", StringComparison.Ordinal)) + 1, "0.5, "), "were expected"),
            })
            {
                Assume.That(text, Is.Not.EqualTo(good), what);
                File.WriteAllText(file, text);
                Assert.That(() => MapFile.Read(file, first.Correspondence.Source, first.Correspondence.Target),
                            Throws.InstanceOf<MarkerException>().With.Message.Contains(problem), what + ": the core rejects it");
                TransferOutcome o = null;
                int rounds = -1;
                Assert.That(() => o = Run(Request("other_neutral", Markers()), out rounds), Throws.Nothing, what + ": no error to the user");
                Assert.That(rounds, Is.EqualTo(6), what + ": recomputed");
                Assert.That(o.CorrespondenceReused, Is.False, what);
                Assert.That(() => MapFile.Read(file, first.Correspondence.Source, first.Correspondence.Target), Throws.Nothing, what + ": the cache file is rewritten whole");
                AssertSameShapes(first, o, what);
            }
            Assert.That(CacheFiles(), Has.Length.EqualTo(1));
        }

        [Test]
        public void GetOrComputeCallsTheComputationOnlyOnAMiss()
        {
            var s = ObjMesh.Read(Path.Combine(_dir, "source_neutral.obj"));
            var t = ObjMesh.Read(Path.Combine(_dir, "other_neutral.obj"));
            var m = Markers();
            int computed = 0;
            MeshCorrespondence Compute()
            {
                computed++;
                return MeshCorrespondence.Compute(s.Positions, s.Triangles, t.Positions, t.Triangles, m, "markers");
            }
            var cache = new CorrespondenceCache(_cacheDir);
            var a = cache.GetOrCompute(s.Positions, s.Triangles, t.Positions, t.Triangles, m, null, Compute, out var use);
            Assert.That((computed, use.Reused, use.StoreFailure), Is.EqualTo((1, false, (string)null)));
            var b = cache.GetOrCompute(s.Positions, s.Triangles, t.Positions, t.Triangles, m, null, Compute, out use);
            Assert.That((computed, use.Reused), Is.EqualTo((1, true)));
            Assert.That(b.DeformedSource, Is.EqualTo(a.DeformedSource));
            Assert.That(b.Vertices.Weight, Is.EqualTo(a.Vertices.Weight));

            // Other options: a miss. With one entry allowed, the older map is dropped.
            cache.MaxEntries = 1;
            cache.GetOrCompute(s.Positions, s.Triangles, t.Positions, t.Triangles, m, new CorrespondenceOptions { Align = false }, Compute, out use);
            Assert.That((computed, use.Reused), Is.EqualTo((2, false)));
            Assert.That(CacheFiles(), Is.EqualTo(new[] { use.File }));

            // A computation that fails (bad markers, cancel) stores nothing.
            var few = new MarkerSet(m.Pairs.Take(2));
            Assert.That(() => cache.GetOrCompute(s.Positions, s.Triangles, t.Positions, t.Triangles, few, null,
                () => MeshCorrespondence.Compute(s.Positions, s.Triangles, t.Positions, t.Triangles, few, "markers"), out use),
                Throws.InstanceOf<MarkerException>());
            Assert.That(CacheFiles(), Has.Length.EqualTo(1));
        }

        [Test]
        public void CacheThatCannotBeWrittenIsSkipped()
        {
            // A file where the cache folder should be: the run still succeeds.
            Directory.CreateDirectory(Path.GetDirectoryName(_cacheDir));
            File.WriteAllText(_cacheDir, "not a folder");
            var o = Run(Request("other_neutral", Markers()), out int rounds);
            Assert.That(rounds, Is.EqualTo(6));
            Assert.That(o.CorrespondenceReused, Is.False);
            Assert.That(o.CorrespondenceNote, Does.Contain("could not be cached"));
            Assert.That(o.Result.Shapes, Has.Length.EqualTo(Request("other_neutral", null).ShapeNames.Count));
        }

        [Test]
        public void ExportWritesTheCachedMapForTheCommandLine()
        {
            var q = Request("other_neutral", Markers());
            string exported = Path.Combine(_dir, "exported", "map.json");
            var e = Assert.Throws<InputException>(() => TransferRunner.ExportMap(q, exported));
            Assert.That(e.Message, Does.Contain("press Generate"));
            Assert.That(File.Exists(exported), Is.False);

            var q1 = Request("other_neutral", Markers());
            q1.ObjOutputFiles = q1.ShapeNames.Select(n => Path.Combine(_dir, "unity", n + ".obj")).ToList();
            var outcome = Run(q1, out _);
            TransferRunner.ExportMap(Request("other_neutral", Markers()), exported);
            Assert.That(File.ReadAllText(exported), Is.EqualTo(File.ReadAllText(outcome.CorrespondenceCacheFile)), "the whole map, rounds included");
            Assert.That(File.ReadAllText(exported), Does.Contain("\"rounds\": [").And.Contain("\"closestPointWeight\""));

            // The command line's generate --map takes it and gives the window's results.
            var cliOut = Path.Combine(_dir, "cli");
            var err = new StringWriter();
            int code = CommandLine.Run(new[] { "generate", "--source-neutral", q.SourceNeutralFile, "--source-shapes", Path.Combine(_dir, "source_expressions"),
                                               "--target-neutral", q.TargetObjFile, "--map", exported, "--out", cliOut, "--quiet" }, new StringWriter(), err);
            Assert.That(code, Is.EqualTo(ExitCode.Success), err.ToString());
            var diagonal = Bounds.Diagonal(ObjMesh.Read(q.TargetObjFile).Positions);
            for (int i = 0; i < q1.ShapeNames.Count; i++)
            {
                var unity = ObjMesh.Read(q1.ObjOutputFiles[i]).Positions;
                var cli = ObjMesh.Read(Path.Combine(cliOut, q1.ShapeNames[i] + ".obj")).Positions;
                double worst = unity.Zip(cli, (a, b) => (a - b).Length).Max();
                Assert.That(worst, Is.LessThanOrEqualTo(1e-9 * diagonal), q1.ShapeNames[i]);
            }

            // Other markers: nothing cached for them.
            var other = Markers();
            other.Pairs.RemoveAt(0);
            Assert.Throws<InputException>(() => TransferRunner.ExportMap(Request("other_neutral", other), exported));
            // Same topology: no map is needed.
            e = Assert.Throws<InputException>(() => TransferRunner.ExportMap(Request("target_neutral", Markers()), exported));
            Assert.That(e.Message, Does.Contain("no correspondence map is needed"));
        }
    }
}
