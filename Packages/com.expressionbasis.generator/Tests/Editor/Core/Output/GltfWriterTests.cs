using System;
using System.Collections.Generic;
using System.Linq;
using ExpressionBasis.Geometry;
using ExpressionBasis.Json;
using ExpressionBasis.Meshes;
using ExpressionBasis.Output;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Output
{
    public class GltfWriterTests
    {
        [Test]
        public void MorphTargetsHoldEachExpressionsDeltasAndNames()
        {
            var target = Procedural.SourceNeutral();
            var shapes = Procedural.SourceShapes();
            var names = Samples.SampleHead.ExpressionNames.ToList();
            var text = GltfWriter.Write(target, shapes, names);
            var gltf = (Dictionary<string, object>)JsonReader.Parse(text, out _);
            var buffer = (Dictionary<string, object>)((List<object>)gltf["buffers"])[0];
            var bytes = Convert.FromBase64String(((string)buffer["uri"]).Split(',')[1]);
            Assert.That(bytes.Length, Is.EqualTo((int)(double)buffer["byteLength"]));
            var accessors = ((List<object>)gltf["accessors"]).Cast<Dictionary<string, object>>().ToList();
            var views = ((List<object>)gltf["bufferViews"]).Cast<Dictionary<string, object>>().ToList();
            var mesh = (Dictionary<string, object>)((List<object>)gltf["meshes"])[0];
            var primitive = (Dictionary<string, object>)((List<object>)mesh["primitives"])[0];
            var targets = (List<object>)primitive["targets"];
            Assert.That(targets.Count, Is.EqualTo(shapes.Count));
            Assert.That(((List<object>)((Dictionary<string, object>)mesh["extras"])["targetNames"]).Cast<string>(), Is.EqualTo(names));
            float[] Read(int accessor)
            {
                var view = views[(int)(double)accessors[accessor]["bufferView"]];
                int offset = (int)(double)view["byteOffset"], length = (int)(double)view["byteLength"];
                var f = new float[length / 4];
                Buffer.BlockCopy(bytes, offset, f, 0, length);
                return f;
            }
            var attributes = (Dictionary<string, object>)primitive["attributes"];
            int positionAccessor = (int)(double)attributes["POSITION"];
            var basis = Read(positionAccessor);
            int n = basis.Length / 3;
            Assert.That(n, Is.GreaterThan(target.VertexCount), "UV seams split positions (the head's seam, the eyes' single UV)");
            Assert.That((int)(double)accessors[(int)(double)attributes["TEXCOORD_0"]]["count"], Is.EqualTo(n));
            Assert.That((int)(double)accessors[(int)(double)attributes["NORMAL"]]["count"], Is.EqualTo(n));
            // Each glTF vertex is a copy of one OBJ position: find it by its (float) coordinates.
            var objIndex = new Dictionary<(float, float, float), int>();
            for (int v = 0; v < target.VertexCount; v++)
                objIndex[((float)target.Positions[v].X, (float)target.Positions[v].Y, (float)target.Positions[v].Z)] = v;
            var of = new int[n];
            for (int i = 0; i < n; i++) of[i] = objIndex[(basis[3 * i], basis[3 * i + 1], basis[3 * i + 2])];
            Assert.That(of.Distinct().Count(), Is.EqualTo(target.VertexCount), "every position has at least one copy");
            for (int e = 0; e < shapes.Count; e++)
            {
                int accessor = (int)(double)((Dictionary<string, object>)targets[e])["POSITION"];
                var delta = Read(accessor);
                var min = ((List<object>)accessors[accessor]["min"]).Select(o => (double)o).ToArray();
                var max = ((List<object>)accessors[accessor]["max"]).Select(o => (double)o).ToArray();
                for (int i = 0; i < n; i++)
                    for (int c = 0; c < 3; c++)
                    {
                        double expected = shapes[e][of[i]][c] - target.Positions[of[i]][c];
                        Assert.That(delta[3 * i + c], Is.EqualTo(expected).Within(1e-5 + 1e-6 * Math.Abs(expected)));
                        Assert.That(delta[3 * i + c], Is.InRange(min[c], max[c]), "accessor bounds hold every value");
                    }
            }
            var indexCount = (int)(double)accessors[(int)(double)primitive["indices"]]["count"];
            Assert.That(indexCount, Is.EqualTo(target.Triangles.Length));
        }
    }

    public class GltfMaterialTests
    {
        [Test]
        public void OnePrimitivePerMaterialSharingTheMorphTargets()
        {
            var mesh = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" +
                                     "usemtl skin\nf 1/1 2/2 3/3\nusemtl lips\nf 1/1 3/3 4/4\n", "two.obj");
            var shape = mesh.Positions.Select(p => p + new Vec3(0, 0, 0.5)).ToArray();
            var gltf = (Dictionary<string, object>)JsonReader.Parse(GltfWriter.Write(mesh, new[] { shape }, new[] { "lift" }), out _);
            var materials = ((List<object>)gltf["materials"]).Cast<Dictionary<string, object>>().Select(m => (string)m["name"]);
            Assert.That(materials, Is.EqualTo(new[] { "skin", "lips" }));
            var primitives = ((List<object>)((Dictionary<string, object>)((List<object>)gltf["meshes"])[0])["primitives"]).Cast<Dictionary<string, object>>().ToList();
            Assert.That(primitives.Select(p => (int)(double)p["material"]), Is.EqualTo(new[] { 0, 1 }));
            Assert.That(primitives.Select(p => ((List<object>)p["targets"]).Count), Is.All.EqualTo(1));
        }
    }
}
