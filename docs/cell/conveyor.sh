#!/bin/sh
# Regenerates docs/cell/conveyor/{path,tip_speed}.png, the README's moving-obstacle
# case, from examples/cell/conveyor_feeder.yaml with the twolink CLI.
# Usage: docs/cell/conveyor.sh [BUILD_DIR]   (default: build; needs gnuplot-nox)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/twolink" plan "$here/../../examples/cell/conveyor_feeder.yaml" -o "$tmp/plan" >/dev/null
"$build/twolink" plot "$tmp/plan" >/dev/null
mkdir -p "$here/conveyor"
cp "$tmp/plan/figures/path.png" "$tmp/plan/figures/tip_speed.png" "$here/conveyor/"
echo "wrote $here/conveyor/path.png and tip_speed.png"
