using System.IO;
using ExpressionBasis.Pipeline;
using UnityEditor;

namespace ExpressionBasis.Samples.Unity
{
    /// <summary>
    /// Writes the project's procedural sample into Assets/ExpressionBasisSample: a source face with
    /// 24 expressions (ARKit-named motions and the six basic emotions), a target face of other
    /// proportions on the same topology, and a target of another topology with its markers — the
    /// same files `expression-basis generate` makes with no arguments. Then open
    /// Window → Expression Basis Generator and drag them in.
    /// </summary>
    public static class ProceduralHeadSample
    {
        const string Folder = "Assets/ExpressionBasisSample";

        [MenuItem("Tools/Expression Basis Generator/Write Procedural Head Sample")]
        public static void Write()
        {
            CommandLine.WriteSample(Folder);
            // One import batch for the sample's files (StartAssetEditing … StopAssetEditing, always closed).
            AssetDatabase.StartAssetEditing();
            try
            {
                foreach (var file in Directory.GetFiles(Folder, "*.obj", SearchOption.AllDirectories))
                    AssetDatabase.ImportAsset(file.Replace('\\', '/'));
            }
            finally
            {
                AssetDatabase.StopAssetEditing();
            }
            EditorUtility.DisplayDialog("Expression Basis Generator",
                "The sample is in " + Folder + ":\n- source_neutral.obj\n- source_expressions/*.obj (24)\n- target_neutral.obj\n" +
                "- other_topology_target.obj and other_topology_markers.json (pairs of vertex indices)\n\n" +
                "Open Window → Expression Basis Generator and drag them in.", "OK");
        }
    }
}
