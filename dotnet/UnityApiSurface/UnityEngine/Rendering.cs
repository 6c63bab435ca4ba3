namespace UnityEngine.Rendering
{
    /// <summary>Runtime/Export/RenderPipeline/RenderPipelineAsset.cs (both branches): a render
    /// pipeline's settings asset. <c>defaultMaterial</c> is the pipeline's own default material
    /// (URP's and HDRP's Lit); the base returns null (the built-in pipeline).</summary>
    public abstract class RenderPipelineAsset : ScriptableObject
    {
        protected abstract RenderPipeline CreatePipeline();
        public virtual Material defaultMaterial => null;
    }

    /// <summary>Runtime/Export/RenderPipeline/RenderPipeline.cs (both branches).</summary>
    public abstract class RenderPipeline
    {
    }

    /// <summary>Runtime/Export/Graphics/GraphicsSettings.bindings.cs (both branches):
    /// <c>currentRenderPipeline</c> is the quality level's pipeline, else <c>defaultRenderPipeline</c>;
    /// null under the built-in pipeline.</summary>
    public sealed class GraphicsSettings : Object
    {
        GraphicsSettings() { }
        public static RenderPipelineAsset defaultRenderPipeline { get; set; }
        public static RenderPipelineAsset currentRenderPipeline => defaultRenderPipeline;
    }
}
