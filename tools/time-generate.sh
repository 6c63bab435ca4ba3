#!/usr/bin/env bash
# Times the built program's process wall for `generate` on the ICT job (issue 10): the 57 ICT
# expressions of generic_neutral_mesh onto identity003.obj, written to a temporary folder.
# Not `dotnet run` (whose build check and host start would be counted): the program that
# `dotnet publish` or `dotnet build` left, run RUNS times, one line per run, then the load.
#   usage: tools/time-generate.sh [ICT_DIR] [RUNS] [PROGRAM] [-- extra generate arguments]
#   PROGRAM: the built expression-basis (default: the publish folder's, else the Release build):
#     dotnet publish dotnet/ExpressionBasis.Cli -c Release -r linux-x64 -p:NativeAot=true (native code,
#     compiled ahead of time: the SDK restores the ILCompiler pack from NuGet and links with the system's
#     C toolchain), or -p:PublishReadyToRun=true (ReadyToRun: the crossgen2 pack); both publish to the
#     same folder. Or dotnet build -c Release.
#   KEEP=DIR keeps the last run's outputs in DIR (to byte-compare two builds' outputs).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
ict="${1:-$here/../shared/data/ict-facekit}"
runs="${2:-5}"
program="${3:-}"
shift $(( $# < 3 ? $# : 3 )) || true
[ "${1:-}" = "--" ] && shift
if [ -z "$program" ]; then
  for p in "$here/dotnet/ExpressionBasis.Cli/bin/Release/net10.0/linux-x64/publish/expression-basis" \
           "$here/dotnet/ExpressionBasis.Cli/bin/Release/net10.0/expression-basis"; do
    if [ -x "$p" ]; then program="$p"; break; fi
  done
fi
[ -n "$program" ] || { echo "no built program: run dotnet publish dotnet/ExpressionBasis.Cli -c Release first" >&2; exit 2; }
shapes=()
for f in "$ict"/*.obj; do
  n="$(basename "$f" .obj)"
  case "$n" in generic_neutral_mesh|identity0[0-9][0-9]) continue ;; esac
  shapes+=("$f")
done
out="$(mktemp -d -t time-generate.XXXXXX)"
trap 'rm -rf "$out"' EXIT
echo "program: $program"
echo "job: ${#shapes[@]} expressions of generic_neutral_mesh onto identity003.obj"
# Process wall, and the CPU time it took (user + sys: less sensitive than the wall to other work on the machine).
TIMEFORMAT='%R %U %S'
for ((i = 1; i <= runs; i++)); do
  rm -rf "$out/out"
  t=$( { time "$program" generate --quiet --source-neutral "$ict/generic_neutral_mesh.obj" --target-neutral "$ict/identity003.obj" \
    --source-shapes "${shapes[@]}" --out "$out/out" "$@" > "$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }; } 2>&1 )
  read -r wall user sys <<< "$t"
  printf 'run %d: process wall %.3f s, CPU %.3f s (user %.3f, sys %.3f); load %s\n' "$i" "$wall" "$(echo "$user + $sys" | bc)" "$user" "$sys" "$(cut -d' ' -f1-3 /proc/loadavg)"
done
if [ -n "${KEEP:-}" ]; then rm -rf "$KEEP"; cp -r "$out/out" "$KEEP"; echo "outputs kept in $KEEP"; fi
