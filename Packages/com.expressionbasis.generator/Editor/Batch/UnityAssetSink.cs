using System.Collections.Generic;
using ExpressionBasis.Pipeline;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>The job's Unity output in batch mode (the job runs on the main thread there): the
    /// target Mesh asset with one blendshape per expression and, when asked, its prefab, made by
    /// the window's own <see cref="OutputWriter"/>.</summary>
    public sealed class UnityAssetSink : IResultSink
    {
        readonly GenerateSettings _settings;
        public OutputPlan Plan { get; }

        public UnityAssetSink(GenerateSettings settings, OutputPlan plan)
        {
            _settings = settings;
            Plan = plan;
        }

        public string Name => "--unity-output";

        public IEnumerable<string> Files
        {
            get
            {
                yield return Plan.MeshAssetPath;
                if (Plan.PrefabPath != null) yield return Plan.PrefabPath;
            }
        }

        public void Write(GenerateResult result)
        {
            var outcome = TransferOutcome.From(result, null);
            var mesh = OutputWriter.BuildMesh(outcome, result.ShapeNames, _settings.TargetName + " Expression Basis");
            OutputWriter.Save(mesh, _settings, Plan);
        }
    }
}
