#!/usr/bin/env bash
# examples/window under Xvfb (GLX on Mesa llvmpipe): fx9 on the window's own context draws the
# thesis's Gaussian into a texture and present()s it; what the window shows must be that render,
# pixel for pixel and the right way up (the two PNGs, written by the same encoder, are compared
# byte for byte). Usage: window_test.sh WINDOW_EXAMPLE SOURCE_DIR
set -uo pipefail
example=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
xvfb-run -a -s "-screen 0 1024x768x24" "$example" "$src/data/left01.jpg" --frames 3 \
  --screenshot "$tmp/window.png" --offscreen "$tmp/texture.png" || { echo "FAIL: the example did not run"; exit 1; }
cmp -s "$tmp/window.png" "$tmp/texture.png" || { echo "FAIL: the window does not show the render"; exit 1; }
# Not a blank picture: the blurred chessboard spans dark and light (PNGs of a flat image are tiny).
size=$(stat -c %s "$tmp/window.png")
[ "$size" -gt 100000 ] || { echo "FAIL: the window's picture is flat ($size bytes)"; exit 1; }
echo "ok: the window shows fx9's render exactly ($size bytes of PNG)"
