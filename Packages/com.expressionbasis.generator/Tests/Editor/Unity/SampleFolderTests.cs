using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Pipeline;
using NUnit.Framework;

namespace ExpressionBasis.Unity.EditorTools.Tests
{
    /// <summary>Tests that run the window's pipeline on the core's procedural sample, written
    /// afresh into a temporary folder for each test and removed after it.</summary>
    public abstract class SampleFolderTests
    {
        protected string _dir;

        [SetUp]
        public void WriteSample()
        {
            _dir = Path.Combine(Path.GetTempPath(), "eb-unity-" + GetType().Name + "-" + Guid.NewGuid().ToString("N"));
            ExpressionBasis.Samples.SampleHeadFiles.Write(_dir);
        }

        [TearDown]
        public void Remove() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

        protected List<string> ShapeFiles() =>
            Directory.GetFiles(Path.Combine(_dir, "source_expressions"), "*.obj").OrderBy(p => p, StringComparer.Ordinal).ToList();

        /// <summary>The sample's expressions onto <paramref name="target"/> (an OBJ of the folder,
        /// by stem), with <paramref name="markers"/> when given.</summary>
        protected TransferRequest Request(string target = "target_neutral", MarkerSet markers = null)
        {
            var shapes = ShapeFiles();
            var request = new TransferRequest
            {
                SourceNeutralFile = Path.Combine(_dir, "source_neutral.obj"),
                ShapeFiles = shapes,
                ShapeNames = shapes.Select(Path.GetFileNameWithoutExtension).ToList(),
                TargetObjFile = Path.Combine(_dir, target + ".obj"),
                TargetName = target,
            };
            if (markers != null)
            {
                request.Markers = markers;
                request.MarkersName = "Assets/Markers.asset";
            }
            return request;
        }
    }
}
