using System.Collections.Generic;
using ExpressionBasis.Geometry;
using ExpressionBasis.IO;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Output
{
    /// <summary>`--preview`: the contact sheet, one cell per expression (neutral first) with the
    /// template's tiles above the target's, the target seen from the front of the aligned source;
    /// `--preview-views` adds the three-quarter view.</summary>
    public sealed class ContactSheetSink : IResultSink
    {
        readonly string _path;
        readonly IReadOnlyList<ContactSheetView> _views;

        public ContactSheetSink(string path, IReadOnlyList<ContactSheetView> views = null)
        {
            _path = path;
            _views = views;
        }

        public string Name => "--preview";
        public IEnumerable<string> Files { get { yield return _path; } }

        public void Write(GenerateResult r)
        {
            var rotation = r.Transfer.Alignment.Rotation;
            var rows = new List<ContactSheet.Row>
            {
                new ContactSheet.Row { Label = "template", Triangles = r.SourceNeutral.Triangles, Colour = (150, 175, 205) },
                new ContactSheet.Row
                {
                    Label = "target", Triangles = r.TargetTriangles, Colour = (215, 175, 150),
                    Forward = rotation * new Vec3(0, 0, -1), Up = rotation * new Vec3(0, 1, 0),
                },
            };
            rows[0].Frames.Add(r.SourceNeutral.Positions);
            rows[0].Frames.AddRange(r.SourceShapes);
            rows[1].Frames.Add(r.TargetPositions);
            rows[1].Frames.AddRange(r.Transfer.Shapes);
            var names = new List<string> { "neutral" };
            names.AddRange(r.ShapeNames);
            AtomicFile.WriteBytes(_path, ContactSheet.Render(rows, names, _views));
        }
    }
}
