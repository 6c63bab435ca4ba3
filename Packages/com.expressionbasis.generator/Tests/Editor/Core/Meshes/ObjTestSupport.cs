using System;
using System.Globalization;
using System.Threading;
using ExpressionBasis.Meshes;
using NUnit.Framework;

namespace ExpressionBasis.Tests.Meshes
{
    // Temporary folders: ExpressionBasis.Tests.TempFolder (Tests/Editor/Core/Support).

    internal static class ObjTestSupport
    {
        /// <summary>Runs <paramref name="body"/> with the thread's current culture set to
        /// <paramref name="cultureName"/>, restoring the previous culture afterwards. The test is
        /// inconclusive (not silently green) if the runtime cannot give that culture its own
        /// decimal comma, e.g. under invariant globalization.</summary>
        public static void WithCulture(string cultureName, Action body)
        {
            var culture = new CultureInfo(cultureName);
            Assume.That(culture.NumberFormat.NumberDecimalSeparator, Is.EqualTo(","),
                $"{cultureName} has no decimal comma here (invariant globalization?): the culture test would prove nothing");
            var previous = Thread.CurrentThread.CurrentCulture;
            var previousUi = Thread.CurrentThread.CurrentUICulture;
            try
            {
                Thread.CurrentThread.CurrentCulture = culture;
                Thread.CurrentThread.CurrentUICulture = culture;
                // The culture really is in effect: a plain ToString() now prints a comma.
                Assert.That(1.5.ToString(), Is.EqualTo("1,5"));
                body();
            }
            finally
            {
                Thread.CurrentThread.CurrentCulture = previous;
                Thread.CurrentThread.CurrentUICulture = previousUi;
            }
        }

        /// <summary>Parses <paramref name="text"/>, expects an <see cref="ObjFormatException"/> on
        /// <paramref name="line"/> whose message reads "name:line: ..." and whose problem contains
        /// <paramref name="problemFragment"/> (when given).</summary>
        public static ObjFormatException AssertFails(string text, string name, int line, string problemFragment = null)
        {
            var e = Assert.Throws<ObjFormatException>(() => ObjMesh.Parse(text, name));
            AssertNames(e, name, line, problemFragment);
            return e;
        }

        public static void AssertNames(ObjFormatException e, string file, int line, string problemFragment = null)
        {
            Assert.That(e.File, Is.EqualTo(file));
            Assert.That(e.Line, Is.EqualTo(line));
            Assert.That(e.Message, Does.Contain(file));
            Assert.That(e.Message, Does.StartWith($"{file}:{line}: "));
            Assert.That(e.Problem, Is.Not.Null.And.Not.Empty);
            Assert.That(e.Message, Does.EndWith(e.Problem));
            if (problemFragment != null)
                Assert.That(e.Problem, Does.Contain(problemFragment).IgnoreCase);
        }

        public static void AssertSameBits(double expected, double actual, string what)
        {
            Assert.That(BitConverter.DoubleToInt64Bits(actual), Is.EqualTo(BitConverter.DoubleToInt64Bits(expected)),
                $"{what}: expected {expected:R}, got {actual:R}");
        }
    }
}
