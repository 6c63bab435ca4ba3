using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using ExpressionBasis.Geometry;
using ExpressionBasis.Meshes;
using ExpressionBasis.Output;
using NUnit.Framework;
using SharpGLTF.Schema2;
using SharpGLTF.Validation;

namespace ExpressionBasis.Tests.Output
{
    /// <summary>
    /// What <see cref="GltfWriter"/> writes, read back by an independent glTF 2.0 implementation
    /// (SharpGLTF, with its schema and model validation strict) rather than by the project's own
    /// JSON reader: the file must load, and the mesh it describes must be the target with one
    /// morph target per expression (names in mesh.extras.targetNames, deltas equal to
    /// expression − neutral, min/max equal to the data's bounds), one primitive per material, the
    /// OBJ's triangles and UVs. .NET only: SharpGLTF is not available to Unity's test run.
    /// </summary>
    public class GltfSharpGltfTests
    {
        static ModelRoot Load(string gltf, TempFolder temp, string name = "out.gltf")
        {
            var path = temp.File(name);
            File.WriteAllText(path, gltf);
            return ModelRoot.Load(path, new ReadSettings { Validation = ValidationMode.Strict });
        }

        [Test]
        public void TheSampleHeadLoadsStrictlyWithEveryExpressionAsAMorphTarget()
        {
            var target = Procedural.SourceNeutral();
            var shapes = Procedural.SourceShapes();
            var names = Samples.SampleHead.ExpressionNames.ToList();
            Check(target, shapes, names);
        }

        [Test]
        public void OnePrimitivePerMaterialEachWithEveryMorphTarget()
        {
            var mesh = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n" +
                                     "usemtl skin\nf 1/1 2/2 3/3\nusemtl lips\nf 1/1 3/3 4/4\nf 2/5 5/2 3/3\n", "two.obj");
            var lift = mesh.Positions.Select(p => p + new Vec3(0, 0, 0.5)).ToArray();
            var twist = mesh.Positions.Select((p, i) => p + new Vec3(0.1 * i, -0.2 * i, 0.05 * i * i)).ToArray();
            var model = Check(mesh, new[] { lift, twist }, new[] { "lift", "twist" });
            Assert.That(model.LogicalMaterials.Select(m => m.Name), Is.EqualTo(new[] { "skin", "lips" }));
        }

        [Test]
        public void AMeshWithoutUvsHasNoTexCoords()
        {
            var mesh = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "quad.obj");
            var open = mesh.Positions.Select((p, i) => p + new Vec3(0, 0.25 * i, -0.5)).ToArray();
            var model = Check(mesh, new[] { open }, new[] { "open" });
            Assert.That(model.LogicalMeshes[0].Primitives[0].GetVertexAccessor("TEXCOORD_0"), Is.Null);
        }

        [TestCase("\"byteLength\": 120,", "\"byteLength\": 124,", TestName = "TheValidatorRejectsABrokenFile(buffer length)")]
        [TestCase("\"weights\": [0]", "\"weights\": [0, 0]", TestName = "TheValidatorRejectsABrokenFile(weights without targets)")]
        [TestCase("\"componentType\": 5126", "\"componentType\": 5123", TestName = "TheValidatorRejectsABrokenFile(integer positions)")]
        public void TheValidatorRejectsABrokenFile(string from, string to)
        {
            // The checks above mean something only if strict validation catches errors. (It does
            // not check accessors' min/max against the data, nor the primitive mode: Check does.)
            var mesh = ObjMesh.Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "tri.obj");
            var text = GltfWriter.Write(mesh, new[] { mesh.Positions.Select(p => p + new Vec3(0, 0, 1)).ToArray() }, new[] { "up" });
            using (var temp = new TempFolder())
            {
                Assert.That(() => Load(text, temp), Throws.Nothing);
                var broken = text.Replace(from, to);
                Assert.That(broken, Is.Not.EqualTo(text), "the mutation applies");
                Assert.That(() => Load(broken, temp, "broken.gltf"), Throws.InstanceOf<Exception>());
            }
        }

        static ModelRoot Check(ObjMesh target, IReadOnlyList<Vec3[]> shapes, IReadOnlyList<string> names)
        {
            var text = GltfWriter.Write(target, shapes, names);
            using (var temp = new TempFolder())
            {
                var model = Load(text, temp);
                Assert.That(model.Asset.Version, Is.EqualTo(new Version(2, 0)));
                Assert.That(model.LogicalMeshes, Has.Count.EqualTo(1));
                Assert.That(model.DefaultScene.VisualChildren.Select(n => n.Mesh), Is.EqualTo(new[] { model.LogicalMeshes[0] }));
                var mesh = model.LogicalMeshes[0];

                // Names and weights of the morph targets.
                var targetNames = mesh.Extras?["targetNames"]?.AsArray().Select(n => (string)n).ToList();
                Assert.That(targetNames, Is.EqualTo(names));
                Assert.That(mesh.MorphWeights, Has.Count.EqualTo(shapes.Count).And.All.EqualTo(0f));

                bool hasUv = target.TexCoords.Length > 0 && target.CornerTexCoord.All(t => t >= 0);
                var objCorners = new HashSet<(int, Vector2)>();
                for (int c = 0; c < target.CornerPosition.Length; c++)
                    objCorners.Add((target.CornerPosition[c], hasUv ? Uv(target, target.CornerTexCoord[c]) : default));

                // One primitive per material used, in the order of the OBJ's materials; faces without one share a primitive without material.
                var materials = target.FaceMaterial.Distinct().OrderBy(m => m).ToList();
                Assert.That(mesh.Primitives.Select(p => p.Material?.LogicalIndex ?? -1).OrderBy(m => m), Is.EqualTo(materials));

                var seenPositions = new HashSet<int>();
                foreach (var primitive in mesh.Primitives)
                {
                    Assert.That(primitive.DrawPrimitiveType, Is.EqualTo(PrimitiveType.TRIANGLES));
                    var positionAccessor = primitive.GetVertexAccessor("POSITION");
                    var positions = positionAccessor.AsVector3Array().ToArray();
                    int n = positions.Length;
                    AssertBounds(positionAccessor, positions);

                    // Each glTF vertex is a copy of one OBJ position (found by its float coordinates) with one of that position's UVs.
                    var of = positions.Select(p => ObjIndex(target, p)).ToArray();
                    seenPositions.UnionWith(of);
                    Vector2[] uvs = null;
                    if (hasUv)
                    {
                        var uvAccessor = primitive.GetVertexAccessor("TEXCOORD_0");
                        Assert.That(uvAccessor, Is.Not.Null);
                        Assert.That(uvAccessor.Count, Is.EqualTo(n));
                        uvs = uvAccessor.AsVector2Array().ToArray();
                        for (int i = 0; i < n; i++)
                            Assert.That(objCorners.Contains((of[i], uvs[i])), Is.True, $"vertex {i}: position {of[i]} never has UV {uvs[i]} in the OBJ");
                    }
                    var normals = primitive.GetVertexAccessor("NORMAL");
                    Assert.That(normals.Count, Is.EqualTo(n));
                    foreach (var normal in normals.AsVector3Array())
                        Assert.That(normal.Length(), Is.EqualTo(1).Within(1e-4));

                    // The triangles are the OBJ's triangles of this primitive's material, with the OBJ corners' UVs.
                    int material = primitive.Material?.LogicalIndex ?? -1;
                    var expected = new List<string>();
                    for (int t = 0; t < target.TriangleCount; t++)
                    {
                        int face = target.TriangleFace[t];
                        if (target.FaceMaterial[face] != material) continue;
                        expected.Add(Triangle(Enumerable.Range(0, 3).Select(k =>
                        {
                            int p = target.Triangles[3 * t + k];
                            int corner = Enumerable.Range(target.FaceStart[face], target.FaceStart[face + 1] - target.FaceStart[face])
                                .Single(c => target.CornerPosition[c] == p);
                            return (p, hasUv ? Uv(target, target.CornerTexCoord[corner]) : default);
                        }).ToArray()));
                    }
                    var actual = primitive.GetTriangleIndices()
                        .Select(tri => Triangle(new[] { tri.Item1, tri.Item2, tri.Item3 }.Select(i => (of[i], hasUv ? uvs[i] : default(Vector2))).ToArray()))
                        .ToList();
                    Assert.That(actual.OrderBy(s => s, StringComparer.Ordinal), Is.EqualTo(expected.OrderBy(s => s, StringComparer.Ordinal)));

                    // Morph targets: one per expression, each the expression's delta at every copy.
                    Assert.That(primitive.MorphTargetsCount, Is.EqualTo(shapes.Count));
                    for (int e = 0; e < shapes.Count; e++)
                    {
                        var morph = primitive.GetMorphTargetAccessors(e);
                        Assert.That(morph.Keys, Is.EqualTo(new[] { "POSITION" }));
                        var accessor = morph["POSITION"];
                        Assert.That(accessor.Count, Is.EqualTo(n));
                        var delta = accessor.AsVector3Array().ToArray();
                        AssertBounds(accessor, delta);
                        for (int i = 0; i < n; i++)
                        {
                            var d = shapes[e][of[i]] - target.Positions[of[i]];
                            for (int c = 0; c < 3; c++)
                                Assert.That(Component(delta[i], c), Is.EqualTo(d[c]).Within(1e-6 + 1e-6 * Math.Abs(d[c])), $"{names[e]}: vertex {i}, axis {c}");
                        }
                    }
                }
                Assert.That(seenPositions, Has.Count.EqualTo(target.VertexCount), "every OBJ position has a copy");
                return model;
            }
        }

        static Vector2 Uv(ObjMesh mesh, int t) => new Vector2((float)mesh.TexCoords[2 * t], (float)(1 - mesh.TexCoords[2 * t + 1]));

        static float Component(Vector3 v, int c) => c == 0 ? v.X : c == 1 ? v.Y : v.Z;

        static int ObjIndex(ObjMesh mesh, Vector3 p)
        {
            var found = Enumerable.Range(0, mesh.VertexCount)
                .Where(v => (float)mesh.Positions[v].X == p.X && (float)mesh.Positions[v].Y == p.Y && (float)mesh.Positions[v].Z == p.Z).ToList();
            Assert.That(found, Has.Count.EqualTo(1), $"glTF position {p} is not exactly one OBJ position");
            return found[0];
        }

        /// <summary>A triangle's corners as text, rotated to start at its least corner (the winding kept).</summary>
        static string Triangle((int position, Vector2 uv)[] corners)
        {
            var text = corners.Select(c => $"{c.position}:{c.uv.X:R},{c.uv.Y:R}").ToArray();
            int first = Enumerable.Range(0, 3).OrderBy(k => text[k], StringComparer.Ordinal).First();
            return string.Join(" ", Enumerable.Range(0, 3).Select(k => text[(first + k) % 3]));
        }

        /// <summary>glTF requires min and max on POSITION accessors (morph targets' too), equal to the data's bounds.</summary>
        static void AssertBounds(Accessor accessor, Vector3[] data)
        {
            var (min, max) = accessor.Bounds;
            Assert.That(min, Has.Count.EqualTo(3));
            Assert.That(max, Has.Count.EqualTo(3));
            for (int c = 0; c < 3; c++)
            {
                Assert.That((float)min[c], Is.EqualTo(data.Min(v => Component(v, c))), $"min[{c}]");
                Assert.That((float)max[c], Is.EqualTo(data.Max(v => Component(v, c))), $"max[{c}]");
            }
        }
    }
}
