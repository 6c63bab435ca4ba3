namespace ExpressionBasis.Pipeline
{
    /// <summary>The one rule every source expression obeys, stated once for the command line and
    /// the Unity window: it has the source neutral's vertices.</summary>
    public static class SourceShapeCheck
    {
        public static void VertexCount(string shapeFile, int shapeVertices, string neutralFile, int neutralVertices)
        {
            if (shapeVertices != neutralVertices)
                throw new InputException($"{shapeFile}: has {shapeVertices} vertices but the source neutral {neutralFile} has {neutralVertices}; every source shape must share the neutral's vertices");
        }
    }
}
