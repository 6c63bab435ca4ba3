using System;
using System.Runtime.InteropServices;
using CSparse.Storage;

namespace ExpressionBasis.Cli
{
    /// <summary>
    /// CHOLMOD's simplicial Cholesky (SuiteSparse), through the system's libcholmod, as a
    /// reference for `bench`: the same matrix, CHOLMOD's own ordering, factor and solve of all
    /// right-hand sides in one dense block. Only for timing; the generator never uses it. Needs
    /// CHOLMOD 3 (SuiteSparse 5, Debian's libcholmod3): the fields set below are at the offsets of
    /// its cholmod_common, which later versions rearrange, so any other version is not used.
    /// </summary>
    public sealed class CholmodReference : IDisposable
    {
        const int Real = 1, SolveA = 0, Simplicial = 0;
        // cholmod_common (CHOLMOD 3.0, 64-bit): int supernodal at 48, int status at 1972, double lnz at 1984.
        const int CommonBytes = 2664, SupernodalOffset = 48, StatusOffset = 1972, LnzOffset = 1984;
        // cholmod_sparse: size_t nrow, ncol, nzmax; void* p at 24, i at 32; x at 48.
        // cholmod_dense: size_t nrow, ncol, nzmax, d; void* x at 32. cholmod_factor: int is_super at 184.
        const int SparseP = 24, SparseI = 32, SparseX = 48, DenseX = 32, FactorIsSuper = 184;

        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate int StartFn(IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate int VersionFn(int[] version);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate IntPtr AllocateSparseFn(UIntPtr nrow, UIntPtr ncol, UIntPtr nzmax, int sorted, int packed, int stype, int xtype, IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate IntPtr AllocateDenseFn(UIntPtr nrow, UIntPtr ncol, UIntPtr d, int xtype, IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate IntPtr AnalyzeFn(IntPtr a, IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate int FactorizeFn(IntPtr a, IntPtr l, IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate IntPtr SolveFn(int sys, IntPtr l, IntPtr b, IntPtr common);
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)] delegate int FreeFn(ref IntPtr item, IntPtr common);

        readonly IntPtr _library, _common;
        readonly StartFn _finish;
        readonly AllocateSparseFn _allocateSparse;
        readonly AllocateDenseFn _allocateDense;
        readonly AnalyzeFn _analyze;
        readonly FactorizeFn _factorize;
        readonly SolveFn _solve;
        readonly FreeFn _freeSparse, _freeDense, _freeFactor;
        public string Version { get; }

        CholmodReference(IntPtr library, string version)
        {
            _library = library;
            Version = version;
            T Get<T>(string name) => Marshal.GetDelegateForFunctionPointer<T>(NativeLibrary.GetExport(library, name));
            _finish = Get<StartFn>("cholmod_finish");
            _allocateSparse = Get<AllocateSparseFn>("cholmod_allocate_sparse");
            _allocateDense = Get<AllocateDenseFn>("cholmod_allocate_dense");
            _analyze = Get<AnalyzeFn>("cholmod_analyze");
            _factorize = Get<FactorizeFn>("cholmod_factorize");
            _solve = Get<SolveFn>("cholmod_solve");
            _freeSparse = Get<FreeFn>("cholmod_free_sparse");
            _freeDense = Get<FreeFn>("cholmod_free_dense");
            _freeFactor = Get<FreeFn>("cholmod_free_factor");
            _common = Marshal.AllocHGlobal(CommonBytes);
            Get<StartFn>("cholmod_start")(_common);
            Marshal.WriteInt32(_common, SupernodalOffset, Simplicial);
        }

        /// <summary>The reference, or null with the reason when no usable libcholmod is found.</summary>
        public static CholmodReference TryLoad(out string why)
        {
            foreach (var name in new[] { "libcholmod.so.3", "libcholmod.so", "libcholmod.dylib", "cholmod.dll", "libcholmod.dll" })
            {
                if (!NativeLibrary.TryLoad(name, out var library)) continue;
                if (!NativeLibrary.TryGetExport(library, "cholmod_version", out var versionExport))
                {
                    why = $"{name} has no cholmod_version (older than CHOLMOD 3)";
                    return null;
                }
                var version = new int[3];
                Marshal.GetDelegateForFunctionPointer<VersionFn>(versionExport)(version);
                string text = $"{version[0]}.{version[1]}.{version[2]}";
                if (version[0] != 3 || IntPtr.Size != 8)
                {
                    why = $"CHOLMOD {text} in {name}: only CHOLMOD 3 (SuiteSparse 5) on 64 bits is known to this reference";
                    return null;
                }
                why = null;
                return new CholmodReference(library, text);
            }
            why = "no libcholmod found (Debian: apt-get install libcholmod3)";
            return null;
        }

        /// <summary>Analyses, factors (simplicial) and solves <paramref name="upper"/> X = B for the
        /// columns of B; returns the seconds of those three steps (copying in and out not counted),
        /// the factor's non-zeros and X.</summary>
        public (double seconds, long factorNonZeros, double[][] solution) Solve(CompressedColumnStorage<double> upper, double[][] b)
        {
            int n = upper.ColumnCount, nnz = upper.ColumnPointers[n], k = b.Length;
            bool sorted = true;
            for (int j = 0; j < n && sorted; j++)
                for (int p = upper.ColumnPointers[j] + 1; p < upper.ColumnPointers[j + 1]; p++)
                    if (upper.RowIndices[p] <= upper.RowIndices[p - 1]) { sorted = false; break; }
            var a = _allocateSparse((UIntPtr)n, (UIntPtr)n, (UIntPtr)nnz, sorted ? 1 : 0, 1, 1, Real, _common);
            var dense = _allocateDense((UIntPtr)n, (UIntPtr)k, (UIntPtr)n, Real, _common);
            if (a == IntPtr.Zero || dense == IntPtr.Zero) throw new InvalidOperationException("CHOLMOD could not allocate the matrix");
            IntPtr factor = IntPtr.Zero, x = IntPtr.Zero;
            try
            {
                Marshal.Copy(upper.ColumnPointers, 0, Marshal.ReadIntPtr(a, SparseP), n + 1);
                Marshal.Copy(upper.RowIndices, 0, Marshal.ReadIntPtr(a, SparseI), nnz);
                Marshal.Copy(upper.Values, 0, Marshal.ReadIntPtr(a, SparseX), nnz);
                var bx = Marshal.ReadIntPtr(dense, DenseX);
                for (int c = 0; c < k; c++) Marshal.Copy(b[c], 0, bx + 8 * n * c, n);

                var clock = System.Diagnostics.Stopwatch.StartNew();
                factor = _analyze(a, _common);
                if (factor == IntPtr.Zero || _factorize(a, factor, _common) == 0 || Marshal.ReadInt32(_common, StatusOffset) != 0)
                    throw new InvalidOperationException($"CHOLMOD could not factor the matrix (status {Marshal.ReadInt32(_common, StatusOffset)})");
                x = _solve(SolveA, factor, dense, _common);
                double seconds = clock.Elapsed.TotalSeconds;
                if (x == IntPtr.Zero) throw new InvalidOperationException("CHOLMOD could not solve");
                if (Marshal.ReadInt32(factor, FactorIsSuper) != 0) throw new InvalidOperationException("CHOLMOD made a supernodal factor although simplicial was asked for");

                long lnz = (long)BitConverter.Int64BitsToDouble(Marshal.ReadInt64(_common, LnzOffset));
                var solution = new double[k][];
                var xx = Marshal.ReadIntPtr(x, DenseX);
                for (int c = 0; c < k; c++) { solution[c] = new double[n]; Marshal.Copy(xx + 8 * n * c, solution[c], 0, n); }
                return (seconds, lnz, solution);
            }
            finally
            {
                if (x != IntPtr.Zero) _freeDense(ref x, _common);
                if (factor != IntPtr.Zero) _freeFactor(ref factor, _common);
                _freeDense(ref dense, _common);
                _freeSparse(ref a, _common);
            }
        }

        public void Dispose()
        {
            _finish(_common);
            Marshal.FreeHGlobal(_common);
            NativeLibrary.Free(_library);
        }
    }
}
