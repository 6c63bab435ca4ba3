using System.IO;
using ExpressionBasis.Pipeline;
using UnityEditor;

namespace ExpressionBasis.Samples.Unity
{
    /// <summary>
    /// Writes the project's procedural sample into Assets/ExpressionBasisSample: a source head with
    /// the six basic expressions (happiness, sadness, anger, surprise, disgust, fear) and a target
    /// head of other proportions on the same topology — the same files `expression-basis generate`
    /// makes with no arguments. Then open Window → Expression Basis Generator and drag them in.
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
                "The sample is in " + Folder + ":\n- source_neutral.obj\n- source_expressions/*.obj (6)\n- target_neutral.obj\n\n" +
                "Open Window → Expression Basis Generator and drag them in.", "OK");
        }
    }
}
