using System;
using System.IO;
using System.Linq;
using System.Text;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    [TestFixture]
    public class AtomicFileTests
    {
        [Test]
        public void WritesANewFileAsUtf8WithoutBom()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("new.obj");
                AtomicFile.WriteAllText(path, "# é\nv 0 0 0\n");
                var bytes = File.ReadAllBytes(path);
                Assert.That(bytes.Take(3).ToArray(), Is.Not.EqualTo(new byte[] { 0xEF, 0xBB, 0xBF }));
                Assert.That(bytes, Is.EqualTo(Encoding.UTF8.GetBytes("# é\nv 0 0 0\n")));
            }
        }

        [Test]
        public void ReplacesTheWholeFileAndLeavesNoTemporaryFiles()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("out.obj");
                var longText = string.Concat(Enumerable.Repeat("v 1.2345678901234567 2 3\n", 1000));
                AtomicFile.WriteAllText(path, longText);
                Assert.That(File.ReadAllText(path), Is.EqualTo(longText));

                // A shorter text must not leave the tail of the longer one behind.
                AtomicFile.WriteAllText(path, "short\n");
                Assert.That(File.ReadAllText(path), Is.EqualTo("short\n"));
                Assert.That(new FileInfo(path).Length, Is.EqualTo(6));

                for (int i = 0; i < 5; i++) AtomicFile.WriteAllText(path, "round " + i);
                Assert.That(File.ReadAllText(path), Is.EqualTo("round 4"));

                var left = Directory.GetFileSystemEntries(tmp.Path).Select(Path.GetFileName).ToArray();
                Assert.That(left, Is.EqualTo(new[] { "out.obj" }));
            }
        }

        [Test]
        public void AnExistingFileOpenForReadingIsReplacedWhole()
        {
            using (var tmp = new TempFolder())
            {
                var path = tmp.File("shared.obj");
                AtomicFile.WriteAllText(path, "old contents that are long\n");
                AtomicFile.WriteAllText(path, "new\n");
                Assert.That(File.ReadAllText(path), Is.EqualTo("new\n"));
                Assert.That(Directory.GetFiles(tmp.Path).Length, Is.EqualTo(1));
            }
        }

        [Test]
        public void CreatesMissingFolders()
        {
            using (var tmp = new TempFolder())
            {
                var path = Path.Combine(tmp.Path, "a", "b", "c.obj");
                AtomicFile.WriteAllText(path, "x");
                Assert.That(File.ReadAllText(path), Is.EqualTo("x"));
                Assert.That(Directory.GetFiles(Path.Combine(tmp.Path, "a", "b")), Is.EqualTo(new[] { path }));
            }
        }

        [Test]
        public void AFailedWriteLeavesNoTemporaryFileBehind()
        {
            using (var tmp = new TempFolder())
            {
                // The target is a folder: the final rename cannot succeed.
                var target = tmp.File("taken.obj");
                Directory.CreateDirectory(target);
                Assert.That(() => AtomicFile.WriteAllText(target, "data"), Throws.InstanceOf<IOException>().Or.InstanceOf<UnauthorizedAccessException>());
                Assert.That(Directory.GetFiles(tmp.Path), Is.Empty);
                Assert.That(Directory.Exists(target), Is.True);
                Assert.That(Directory.GetFileSystemEntries(target), Is.Empty);
            }
        }

        [Test]
        public void AnObjWrittenAtomicallyReadsBack()
        {
            using (var tmp = new TempFolder())
            {
                var template = ObjMesh.Parse("o q\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n", "q.obj");
                var positions = template.Positions.Select(p => 0.1 * p).ToArray();
                var path = tmp.File("q-out.obj");
                AtomicFile.WriteAllText(path, MeshToString.Write(template, positions));
                var back = ObjMesh.Read(path);
                Assert.That(back.Positions, Is.EqualTo(positions));
                Assert.That(back.FaceStart, Is.EqualTo(new[] { 0, 4 }));
                Assert.That(Directory.GetFiles(tmp.Path).Select(Path.GetFileName), Is.EqualTo(new[] { "q-out.obj" }));
            }
        }

        [Test]
        public void SamePathSeesThroughDifferentSpellings()
        {
            using (var tmp = new TempFolder())
            {
                var a = tmp.File("x.obj");
                var sep = Path.DirectorySeparatorChar;
                Assert.That(AtomicFile.SamePath(a, Path.Combine(tmp.Path, ".", "x.obj")), Is.True);
                Assert.That(AtomicFile.SamePath(a, Path.Combine(tmp.Path, "sub", "..", "x.obj")), Is.True);
                Assert.That(AtomicFile.SamePath(tmp.Path + sep, tmp.Path), Is.True);
                Assert.That(AtomicFile.SamePath(a, tmp.File("y.obj")), Is.False);
                Assert.That(AtomicFile.SamePath(a, Path.Combine(tmp.Path, "sub", "x.obj")), Is.False);
            }
        }
    }
}
