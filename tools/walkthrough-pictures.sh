#!/usr/bin/env bash
# Remakes the ARKit walkthrough's pictures (Documentation~/images/walkthrough-*.png) from the
# page's own commands: runs every fenced `expression-basis …` line of walkthrough-arkit.md, in
# order, on the ICT Face Model in a temporary folder (as WalkthroughTests does), copies the
# pictures the program drew, and cuts out or reduces three of them with ImageMagick's `convert`
# (the template's row of check.png, the whole contact sheet at 22%, the face in the suggested
# markers' preview at 2x), so that each stays a few hundred KB.
#   usage: tools/walkthrough-pictures.sh [ICT_DIR] [PROGRAM]
#   PROGRAM: the built expression-basis (default: the Release build; dotnet build -c Release).
#   needs: convert (apt-get install imagemagick)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
ict="$(cd "${1:-$here/../shared/data/ict-facekit}" && pwd)"
program="${2:-$here/dotnet/ExpressionBasis.Cli/bin/Release/net10.0/expression-basis}"
doc="$here/Packages/com.expressionbasis.generator/Documentation~"
images="$doc/images"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

# The page's commands, with its folder names put to real ones (single-quoted globs stay quoted,
# so the program expands them, as the page says).
awk '/^```/ { fenced = !fenced; next } fenced && /^expression-basis / { print }' "$doc/walkthrough-arkit.md" |
while IFS= read -r line; do
  line="${line//ict-facekit/$ict}"
  line="${line/#expression-basis /\"\$program\" }"
  echo "+ ${line:0:120}…" >&2
  eval "$line" < /dev/null 2>> "$work/log" || { cat "$work/log" >&2; exit 1; }
done

m="$work/my-character"
cp "$m/suggested-markers.png" "$images/walkthrough-suggested-markers.png"
cp "$m/try.png" "$images/walkthrough-try-markers.png"
cp "$m/try-suggested.png" "$images/walkthrough-try-suggested.png"
cp "$m/check.png" "$images/walkthrough-check.png"
cp "$m/gltf-preview.png" "$images/walkthrough-gltf-preview.png"
# The template's row: the upper 318 of check.png's 584 rows (its title, labels and template tiles).
convert "$m/check.png" -crop 2222x318+0+0 +repage -resize 60% -strip "$images/walkthrough-template.png"
convert "$m/contact_sheet.png" -resize 22% -strip "$images/walkthrough-contact-sheet.png"
# The character's face in the preview's front view, enlarged without smoothing so the dots stay sharp.
convert "$m/suggested-markers.png" -crop 300x230+590+140 +repage -filter point -resize 200% -strip "$images/walkthrough-suggested-close-up.png"
ls -l "$images"
