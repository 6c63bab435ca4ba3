using System;
using ExpressionBasis.Correspondence;
using ExpressionBasis.Meshes;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>One line for the window per failure. OBJ and marker errors already read
    /// "file:line: problem"; background tasks wrap them, so unwrap first.</summary>
    public static class ErrorText
    {
        public static string Describe(Exception e)
        {
            while (e is AggregateException a && a.InnerExceptions.Count > 0) e = a.InnerExceptions[0];
            if (e is System.Reflection.TargetInvocationException t && t.InnerException != null) e = t.InnerException;
            switch (e)
            {
                case ObjFormatException o: return o.Message;
                case MarkerException m: return "Correspondence markers: " + m.Message;
                case OperationCanceledException _: return "Cancelled: nothing was written.";
                default: return e.Message;
            }
        }
    }
}
