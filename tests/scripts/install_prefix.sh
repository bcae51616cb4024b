#!/usr/bin/env bash
# An install into another prefix touches nothing outside it.
# Usage: install_prefix.sh BUILD_DIR PYTHON_MAJOR PYTHON_MINOR
# A stand-in `python3` first on PATH claims to be another interpreter of the build's
# Python version with its site-packages in a folder of its own: an install that wrote
# a .pth for it (as installs did for any prefix) leaves a file there and fails here.
set -euo pipefail
build=$1 major=$2 minor=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin" "$work/other-site" "$work/prefix"
cat > "$work/bin/python3" <<STUB
#!/bin/sh
echo "$major;$minor;$work/other-site;$work/bin/python3"
STUB
chmod +x "$work/bin/python3"

# The real python3 on PATH: its twolink.pth (if any) must not change either.
real_site=$(python3 -c 'import site; print(site.getsitepackages()[0])' 2>/dev/null || true)
before=""
[ -n "$real_site" ] && [ -f "$real_site/twolink.pth" ] && before=$(cat "$real_site/twolink.pth")

rm -f "$build/install_manifest.txt"
PATH="$work/bin:$PATH" cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"

status=0
if [ -n "$(ls -A "$work/other-site")" ]; then
  echo "FAIL: the install wrote outside its prefix: $(ls -A "$work/other-site")"
  cat "$work/install.log"
  status=1
fi
# Every file the install lists lies under the prefix.
while IFS= read -r f; do
  case "$f" in
    "$work/prefix"/*) ;;
    *) echo "FAIL: installed outside the prefix: $f"; status=1 ;;
  esac
done < "$build/install_manifest.txt"
[ -s "$build/install_manifest.txt" ] || { echo "FAIL: nothing was installed"; status=1; }
after=""
[ -n "$real_site" ] && [ -f "$real_site/twolink.pth" ] && after=$(cat "$real_site/twolink.pth")
if [ "$before" != "$after" ]; then
  echo "FAIL: $real_site/twolink.pth changed: '$before' -> '$after'"
  status=1
fi
grep -q "Not writing twolink.pth" "$work/install.log" ||
  { echo "FAIL: the install did not say why it wrote no .pth"; cat "$work/install.log"; status=1; }
[ "$status" -eq 0 ] && echo "ok: $(wc -l < "$build/install_manifest.txt") files, all under the prefix"
exit "$status"
