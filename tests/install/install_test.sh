#!/usr/bin/env bash
# cmake --install into a scratch prefix, then what a user of the installed tree does: a CMake
# project (examples/headless) through find_package(fx9 CONFIG), the same program through
# pkg-config, a stereo pair rectified through fx9::vision (examples/rectify, both ways, on the
# bundled data), and the installed fx9 tool; then the .deb from cpack, unpacked and run.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {
  local what=$1
  shift
  if "$@" >"$tmp/log" 2>&1; then echo "ok: $what"; else echo "FAIL: $what"; tail -20 "$tmp/log"; failures=$((failures + 1)); fi
}
prefix=$tmp/usr
check "cmake --install into a scratch prefix" cmake --install "$build" --prefix "$prefix"
check "headers, libraries, package files and effects are installed" test -f "$prefix/include/fx9/runtime/effect.h" \
  -a -f "$prefix/lib/libfx9_runtime.a" -a -f "$prefix/lib/cmake/fx9/fx9Config.cmake" \
  -a -f "$prefix/lib/pkgconfig/fx9.pc" -a -f "$prefix/share/fx9/effects/grey.fx"
check "a consumer configures with find_package(fx9 CONFIG)" \
  cmake -S "$src/examples/headless" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix"
check "the consumer builds against fx9::runtime and fx9::hostmath" cmake --build "$tmp/consumer"
check "the consumer runs an installed effect and gets the formula's value" "$tmp/consumer/headless_example"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
check "pkg-config knows fx9" pkg-config --exists fx9
check "the same program builds through pkg-config --static" bash -c "c++ -std=c++20 \
  -DEFFECTS_DIR='\"$(pkg-config --variable=effectsdir fx9)\"' '$src/examples/headless/main.cpp' \
  \$(pkg-config --cflags --libs --static fx9) -o '$tmp/pc_example'"
check "and runs" "$tmp/pc_example"
# fx9::vision: its headers without the build-tree-only OpenCV yardstick, a consumer that
# rectifies the bundled pair 01 and writes the rectified pair.
check "vision's library and headers are installed (not the OpenCV yardstick's)" test -f \
  "$prefix/lib/libfx9_vision.a" -a -f "$prefix/include/fx9/vision/stereo_rectifier.h" \
  -a ! -e "$prefix/include/fx9/vision/opencv_rectifier.h"
check "a vision consumer configures with find_package(fx9 CONFIG)" \
  cmake -S "$src/examples/rectify" -B "$tmp/rectify" -DCMAKE_PREFIX_PATH="$prefix"
check "it builds against fx9::vision" cmake --build "$tmp/rectify"
check "it rectifies the bundled pair 01 and writes the rectified pair" bash -c "'$tmp/rectify/rectify_example' \
  '$src/data' '$tmp/rectified' && test -s '$tmp/rectified/left_rect.png' -a -s '$tmp/rectified/right_rect.png'"
check "the rectify example builds through pkg-config --static" bash -c "c++ -std=c++20 \
  -DEFFECTS_DIR='\"$(pkg-config --variable=effectsdir fx9)\"' '$src/examples/rectify/main.cpp' \
  \$(pkg-config --cflags --libs --static fx9) -o '$tmp/pc_rectify'"
check "and rectifies the pair" "$tmp/pc_rectify" "$src/data" "$tmp/pc_rectified"
check "the installed fx9 tool runs" bash -c "'$prefix/bin/fx9' --version | grep -q '^fx9 '"
check "the installed front end draws through the GL tools in libexec/fx9" bash -c "test -x '$prefix/libexec/fx9/fx9-gl' \
  && '$prefix/bin/fx9' run '$prefix/share/fx9/effects/grey.fx' -o '$tmp/installed_grey.png' && test -s '$tmp/installed_grey.png'"
# man fx9: generated from the tool's help, so every subcommand has its section.
if command -v help2man >/dev/null && command -v man >/dev/null; then
  check "man fx9 works from the installed tree" bash -c "MANPAGER=cat man -M '$prefix/share/man' fx9 | grep -q 'run Direct3D 9 effect files'"
  check "the man page has a section for every subcommand" bash -c "page=\$(MANPAGER=cat man -M '$prefix/share/man' fx9); \
    for sub in \$('$prefix/bin/fx9' --help | sed -n '/^Subcommands:/,\$p' | awk 'NR>1 {print \$1}'); do \
      echo \"\$page\" | grep -q \"fx9 \$sub\" || { echo missing \$sub; exit 1; }; done"
fi
# The installed tool compiles an installed effect.
check "the installed tool compiles an installed effect" "$prefix/bin/fx9" check "$prefix/share/fx9/effects/grey.fx"
# The Debian package: built by cpack, unpacked into a scratch root (dpkg -x), run from there.
# Three packages: fx9 (the compiler, no GL), fx9-gl (the commands that draw), fx9-dev.
check "cpack -G DEB builds the packages" cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/deb"
deb=$(ls "$tmp"/deb/fx9_*.deb 2>/dev/null | head -1)
gl_deb=$(ls "$tmp"/deb/fx9-gl_*.deb 2>/dev/null | head -1)
dev_deb=$(ls "$tmp"/deb/fx9-dev_*.deb 2>/dev/null | head -1)
check "the compiler's package needs no GL (nor OpenCV, OpenImageIO, Assimp, cairo, GLFW)" bash -c "dpkg-deb -f '$deb' Depends \
  | tee /dev/stderr | grep -q 'libc6' && ! dpkg-deb -f '$deb' Depends | grep -Eiq 'mesa|egl|libgl|opencv|openimageio|assimp|cairo|glfw'"
check "fx9-gl depends on fx9 and on OSMesa and EGL, which the runtime opens" bash -c "dpkg-deb -f '$gl_deb' Depends \
  | tee /dev/stderr | grep -q 'fx9 (= ' && dpkg-deb -f '$gl_deb' Depends | grep -q 'libosmesa6' \
  && dpkg-deb -f '$gl_deb' Depends | grep -q 'libegl1'"
check "fx9-dev depends on the Debian packages fx9 builds on" bash -c "dpkg-deb -f '$dev_deb' Depends | tee /dev/stderr \
  | grep -q 'glslang-dev'"
check "dpkg -x unpacks the compiler's package alone" dpkg -x "$deb" "$tmp/compiler"
check "fx9 --version runs from it" bash -c "'$tmp/compiler/usr/bin/fx9' --version | grep -q '^fx9 '"
check "the compiler alone checks the packaged effects" "$tmp/compiler/usr/bin/fx9" check "$tmp/compiler/usr/share/fx9/effects"
check "without fx9-gl, fx9 run exits 1 naming the package" bash -c "'$tmp/compiler/usr/bin/fx9' run \
  '$tmp/compiler/usr/share/fx9/effects/grey.fx' -o '$tmp/none.png' 2>'$tmp/err'; test \$? -eq 1 && grep -q 'fx9-gl' '$tmp/err'"
check "dpkg -x unpacks fx9 and fx9-gl" bash -c "dpkg -x '$deb' '$tmp/root' && dpkg -x '$gl_deb' '$tmp/root'"
check "fx9 run draws from the unpacked packages" bash -c "'$tmp/root/usr/bin/fx9' run \
  '$tmp/root/usr/share/fx9/effects/grey.fx' -o '$tmp/deb_grey.png' && test -s '$tmp/deb_grey.png'"
exit $((failures > 0))
