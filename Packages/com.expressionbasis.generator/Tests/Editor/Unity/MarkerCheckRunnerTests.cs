using System.IO;
using System.Linq;
using System.Threading;
using ExpressionBasis.Correspondence;
using ExpressionBasis.IO;
using ExpressionBasis.Meshes;
using ExpressionBasis.Samples;
using NUnit.Framework;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>The window's path with markers swapped left/right: refused with the reason (and the
    /// toggle that overrides it), or with "Accept markers with a large residual" used, the warning
    /// in the outcome the window shows.</summary>
    public class MarkerCheckRunnerTests : SampleFolderTests
    {
        [SetUp]
        public void WriteOtherTessellation()
        {
            var target = SampleHead.Neutral(DifferentTopologyRunnerTests.Other, "other_neutral");
            AtomicFile.WriteAllText(Path.Combine(_dir, "other_neutral.obj"), MeshToString.Write(target, target.Positions));
        }

        /// <summary>The grid markers with each target replaced by its left/right counterpart's
        /// (segment j ↔ 8 − j around the head, the two eyes exchanged).</summary>
        static MarkerSet Swapped()
        {
            var good = DifferentTopologyRunnerTests.GridMarkers().ToMarkerSet();
            var mirror = new int[good.Pairs.Count];
            for (int k = 0; k < 7; k++)
                for (int j = 0; j < 8; j++) mirror[8 * k + j] = 8 * k + (8 - j) % 8;
            mirror[56] = 58; mirror[57] = 59; mirror[58] = 56; mirror[59] = 57;
            return new MarkerSet(good.Pairs.Select((p, i) => new MarkerPair(p.Source, good.Pairs[mirror[i]].Target, p.Name)));
        }

        [Test]
        public void SwappedMarkersAreRefusedWithTheReasonAndTheToggle()
        {
            var e = Assert.Throws<MarkerException>(() => new TransferRunner().Run(Request("other_neutral", Swapped()), CancellationToken.None));
            string shown = ErrorText.Describe(e);
            Assert.That(shown, Does.StartWith("Correspondence markers: Assets/Markers.asset: the markers do not fit the target"));
            Assert.That(shown, Does.Contain("swapped left/right").And.Contain("Accept markers with a large residual"));
        }

        [Test]
        public void AcceptedMarkersGiveTheWarningTheWindowShows()
        {
            var q = Request("other_neutral", Swapped());
            q.AcceptMarkers = true;
            Assert.That(TransferRunner.JobRequest(q).AcceptMarkers, Is.True, "the window's request → the job's");
            var outcome = new TransferRunner().Run(q, CancellationToken.None);
            Assert.That(outcome.Job.Warnings, Has.Count.EqualTo(1));
            Assert.That(outcome.Job.Warnings[0], Does.StartWith("Assets/Markers.asset: markers accepted (--accept-markers)").And.Contain("swapped left/right"));
            Assert.That(outcome.Job.MarkerCheck.Accepted, Is.True);
        }

        [Test]
        public void GoodMarkersGiveNoWarning()
        {
            var outcome = new TransferRunner().Run(Request("other_neutral", DifferentTopologyRunnerTests.GridMarkers().ToMarkerSet()), CancellationToken.None);
            Assert.That(outcome.Job.Warnings, Is.Empty);
            Assert.That(outcome.Job.MarkerCheck.Rms, Is.LessThan(1e-6), "the same head at another resolution, markers where both grids have a vertex");
            Assert.That(new GenerateSettings().AcceptMarkers, Is.False, "refusing is the default");
        }
    }
}
