using System;
using System.IO;
using ExpressionBasis.Pipeline;
using UnityEditor;
using UnityEngine;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// For pipelines: Unity -batchmode -quit -projectPath P
    ///   -executeMethod ExpressionBasis.Unity.EditorTools.BatchMode.Generate
    ///   --source-neutral S.obj --source-shapes DIR --target-neutral T.obj --out DIR ...
    /// Same options, messages and exit codes as the expression-basis command line, because both
    /// go through the shared CommandLine and the core's one GenerateJob. With --unity-output
    /// Assets/DIR (and optionally --prefab, --overwrite) the job gets one more sink, the window's
    /// Mesh asset with one blendshape per expression and the prefab (<see cref="BatchUnityOutput"/>).
    /// </summary>
    public static class BatchMode
    {
        public static void Generate()
        {
            var args = BatchArguments.Extract(Environment.GetCommandLineArgs());
            int code;
            var output = new StringWriter();
            var errors = new StringWriter();
            if (args == null)
            {
                errors.WriteLine("error: no generate options after -executeMethod\n\n" + CommandLine.GenerateUsage + "\n\n" + BatchUnityOutput.Usage);
                code = ExitCode.Usage;
            }
            else if (BatchUnityOutput.Requested(args)) code = BatchUnityOutput.Run(args, output, errors);
            else code = CommandLine.Run(args, output, errors);
            // Unity's log is where batch-mode output is read; stdout may not be captured.
            if (output.ToString().Length > 0) Debug.Log(output.ToString());
            if (errors.ToString().Length > 0)
            {
                if (code == ExitCode.Success) Debug.Log(errors.ToString());
                else Debug.LogError(errors.ToString());
            }
            EditorApplication.Exit(code);
        }
    }
}
