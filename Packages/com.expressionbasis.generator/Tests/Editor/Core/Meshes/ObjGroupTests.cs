using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    /// <summary>OBJ groups and objects (<c>g</c>, <c>o</c>): kept per face, with or without the
    /// file's layout, so that the log can name a mesh's pieces.</summary>
    public class ObjGroupTests
    {
        const string Text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\no Head\nf 1 3 4\ng teeth upper\nf 2 3 4\ng\nf 1 2 4\n";

        [TestCase(true)]
        [TestCase(false)]
        public void EachFaceHasTheLastGroupBeforeIt(bool keepLayout)
        {
            var m = ObjMesh.Parse(Text, "g.obj", keepLayout);
            Assert.That(m.Groups, Is.EqualTo(new[] { "Head", "teeth upper" }));
            Assert.That(m.FaceGroup, Is.EqualTo(new[] { -1, 0, 1, -1 }));
        }

        [Test]
        public void GroupsDoNotChangeTheFileWrittenBack()
        {
            var m = ObjMesh.Parse(Text, "g.obj");
            Assert.That(MeshToString.Write(m, m.Positions), Does.Contain("o Head\n").And.Contain("g teeth upper\n"));
        }
    }
}
