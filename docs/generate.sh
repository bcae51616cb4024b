#!/bin/sh
# Regenerates the committed figures of the paper's example from scratch:
#   docs/report.md                        the paper and twolink side by side
#   docs/figures/error_norm_61_121.png    the paper's Fig. 10
#   docs/paper-61/figures/*.png, motion.gif
#   docs/paper-121/figures/*.png
#   docs/optimal-61/figures/*.png         the time-optimal method on the same example
#   docs/cell/path.png, clearance.png     the SCARA beside a fixture (README "The cell")
#   docs/figures/viewer_paper_61.png      the viewer of paper-61 at t = 20 s (needs
#                                         chromium, chromium-driver, python3-selenium)
# (PNG and one GIF only: the SVGs, scripts and data stay out of the repository;
# `twolink paper -o DIR` writes them all.)
# Usage: docs/generate.sh [BUILD_DIR]      BUILD_DIR holds the twolink binary (default: build)
# Needs gnuplot (Debian: gnuplot-nox).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$build/twolink" paper -o "$tmp/paper" >/dev/null
test -f "$tmp/paper/report.md" || { echo "twolink paper drew no figures: is gnuplot-nox installed?" >&2; exit 2; }

for d in paper-61 paper-121 optimal-61; do
  rm -rf "${here:?}/$d"
  mkdir -p "$here/$d/figures"
  cp "$tmp/paper/$d/figures/"*.png "$here/$d/figures/"
done
cp "$tmp/paper/paper-61/figures/motion.gif" "$here/paper-61/figures/"
rm -rf "${here:?}/figures"
mkdir -p "$here/figures"
cp "$tmp/paper/figures/"*.png "$here/figures/"
cp "$tmp/paper/report.md" "$here/report.md"
"$build/twolink" view "$tmp/paper/paper-61" >/dev/null
/usr/bin/python3 "$here/../tools/viewer_screenshot.py" "$tmp/paper/paper-61/viewer.html" \
  "$here/figures/viewer_paper_61.png" --time 20 --size 1400x900 >/dev/null ||
  echo "docs/figures/viewer_paper_61.png not drawn (see above)" >&2
# The cell (README "The cell"): the SCARA beside a fixture.
"$build/twolink" plan "$here/../examples/cell/scara_fixture.yaml" -o "$tmp/cell" --plot >/dev/null
mkdir -p "$here/cell"
cp "$tmp/cell/figures/path.png" "$tmp/cell/figures/clearance.png" "$here/cell/"
echo "wrote $here/report.md and its figures"
