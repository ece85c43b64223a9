#!/usr/bin/env bash
# The user guide's pictures, drawn by the program itself (no display needed): README's
# docs/images/golf_lwr4.png is the final.png of the shipped golf_lwr4 scene's result, as
# `isoemp run assets/scenes/golf_lwr4.json --png` writes it. Run it again after a change to
# that scene, its search or the renderer:
#   scripts/make_docs_images.sh [ISOEMP]     (default build/app/cli/isoemp)
#   cmake --build build --target docs_images
set -euo pipefail
cd "$(dirname "$0")/.."
isoemp="${1:-build/app/cli/isoemp}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$isoemp" run assets/scenes/golf_lwr4.json --png --size 800x600 --out "$work/golf_lwr4" --quiet
mkdir -p docs/images
# Renamed into place, so that an interrupted run never leaves half a picture.
cp "$work/golf_lwr4/final.png" docs/images/.golf_lwr4.png.tmp
mv docs/images/.golf_lwr4.png.tmp docs/images/golf_lwr4.png
echo "docs/images/golf_lwr4.png: $(grep -o '"verdict": *"[^"]*"' "$work/golf_lwr4/summary.json")"
