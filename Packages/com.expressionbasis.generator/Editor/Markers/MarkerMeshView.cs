using System.IO;
using ExpressionBasis.Meshes;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace ExpressionBasis.Unity.EditorTools
{
    /// <summary>
    /// One side of the marker tool: a temporary scene object showing the source or target mesh
    /// built from the OBJ file (so vertex indices are the file's), with the map from its Unity
    /// vertices to OBJ positions and back.
    /// </summary>
    public sealed class MarkerMeshView
    {
        public GameObject Object;
        public UnityMeshLayout Layout;
        public Vector3[] Vertices;
        public int[] FirstCopy;
        public Vector3 Offset;
        public float Radius;
        /// <summary>The shown mesh's asset path and its fingerprint in the markers' index space
        /// (<see cref="MarkerMeshes"/>), recorded in the marker asset with each pair.</summary>
        public string Path;
        public ExpressionBasis.Correspondence.MeshFingerprint Fingerprint;

        public static MarkerMeshView Create(Object asset, string label, float side)
        {
            if (asset == null) return null;
            string path = AssetDatabase.GetAssetPath(asset);
            Mesh mesh;
            UnityMeshLayout layout;
            ExpressionBasis.Correspondence.MeshFingerprint fingerprint;
            // An OBJ asset is read from its file (the file's vertex order); a Mesh (also one
            // imported from an OBJ) is Unity's, welded by position, as Generate uses it.
            if (ShapeList.IsObj(path) && !(asset is Mesh))
            {
                var obj = ObjMesh.Read(System.IO.Path.GetFullPath(path));
                mesh = UnityMeshBuilder.FromObj(obj, out layout);
                fingerprint = ExpressionBasis.Correspondence.MeshFingerprint.Of(obj.VertexCount, obj.Triangles);
            }
            else
            {
                var source = TargetResolver.MeshOf(asset);
                if (source == null) return null;
                var welded = MeshWelder.Weld(source);
                layout = welded.Layout;
                fingerprint = MarkerMeshes.OfWelded(welded);
                mesh = UnityMeshBuilder.CreateMesh(layout, source.name);
            }
            mesh.hideFlags = HideFlags.HideAndDontSave;
            var view = new MarkerMeshView { Layout = layout, Vertices = layout.Vertices, Path = path, Fingerprint = fingerprint };
            MeshBounds.Sphere(view.Vertices, out var center, out view.Radius);
            view.Offset = new Vector3(side * 1.2f * view.Radius, 0f, 0f) - center;
            view.FirstCopy = new int[layout.PositionCount];
            for (int p = 0; p < view.FirstCopy.Length; p++) view.FirstCopy[p] = -1;
            for (int v = layout.VertexCount - 1; v >= 0; v--) view.FirstCopy[layout.VertexToPosition[v]] = v;

            view.Object = new GameObject(label) { hideFlags = HideFlags.DontSave };
            view.Object.transform.position = view.Offset;
            view.Object.AddComponent<MeshFilter>().sharedMesh = mesh;
            // One material per submesh (an OBJ has one submesh per usemtl), else only the first draws.
            view.Object.AddComponent<MeshRenderer>().sharedMaterials = MaterialSlots.For(mesh.subMeshCount, null, OutputWriter.DefaultMaterial());
            return view;
        }

        /// <summary>World position of OBJ position <paramref name="p"/>, or null if out of range.</summary>
        public Vector3? PositionOf(int p)
        {
            if (p < 0 || p >= FirstCopy.Length || FirstCopy[p] < 0) return null;
            return Vertices[FirstCopy[p]] + Offset;
        }

        public int Pick(Ray ray, out float depth)
        {
            int v = VertexPicker.Pick(Vertices, Offset, ray, 0.03f * Radius, out depth);
            return v < 0 ? -1 : Layout.VertexToPosition[v];
        }

        public void Destroy()
        {
            if (Object == null) return;
            var mf = Object.GetComponent<MeshFilter>();
            if (mf != null && mf.sharedMesh != null) UnityEngine.Object.DestroyImmediate(mf.sharedMesh);
            UnityEngine.Object.DestroyImmediate(Object);
            Object = null;
        }
    }
}
