#!/usr/bin/env bash
# The compiler loads no GL (issue 23): fx9 check, translate and disasm work on a machine where
# OpenGL is not installed, and the commands that draw say what is missing.
#   no_gl_test.sh FX9 FX9_GL HIDE_LIBRARIES_SO LIBFX9_FX LIBFX9_RUNTIME   (from the source tree)
# "Not installed" is made by an rtld-audit library (hide_libraries.c, through LD_AUDIT): the
# dynamic loader finds no file named libOSMesa*, libEGL*, libGL*, libGLX*, libOpenGL* or
# libGLdispatch*, neither for a DT_NEEDED entry nor for dlopen, in fx9 and in every process it
# starts. That needs no privileges, containers or namespaces. Because a loader-level trick could
# hide only what is searched for, the link itself is checked too: readelf -d for what fx9 lists
# as needed and ldd for everything that would be loaded with it.
set -u
fx9=$1 fx9_gl=$2 hide=$3 fx_lib=$4 runtime_lib=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME="$tmp/cache"
passed=0 failed=0
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
gl_libs='libOSMesa|libEGL|libGL|libGLX|libOpenGL|libGLdispatch'
hidden=libOSMesa.so:libEGL.so:libGL.so:libGLX.so:libOpenGL.so:libGLdispatch.so
no_gl() { LD_AUDIT=$hide FX9_HIDE=$hidden "$@"; }
needed() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'; }

# What the executables and libraries link.
needed "$fx9" >"$tmp/needed"
check "readelf -d: fx9 needs no GL library" bash -c "! grep -Eq '$gl_libs' '$tmp/needed'"
check "readelf -d: fx9 needs only the C and C++ runtimes (no OpenCV, OpenImageIO, Assimp, cairo, GLFW)" \
  bash -c "! grep -Evq '^(libstdc\+\+|libm|libgcc_s|libc|libdl|libpthread|librt|libasan|libubsan)\.so' '$tmp/needed'"
check "ldd: nothing fx9 loads is a GL library" bash -c "! ldd '$fx9' | grep -Eq '$gl_libs'"
check "readelf -d: fx9-gl does not need libOSMesa or libEGL (the runtime opens them itself)" \
  bash -c "! readelf -d '$fx9_gl' | grep NEEDED | grep -Eq 'libOSMesa|libEGL'"
for lib in "$fx_lib" "$runtime_lib"; do
  name=$(basename "$lib")
  case $lib in
    *.a)  # a static library has no NEEDED entries: no reference to an OSMesa, EGL or GL function
      check "nm -u: $name calls no OSMesa, EGL or GL function directly" \
        bash -c "! nm -u '$lib' 2>/dev/null | grep -Eq ' (OSMesa|egl[A-Z]|glX|gl[A-Z])'" ;;
    *)
      check "readelf -d: $name needs no GL library" bash -c "! readelf -d '$lib' | grep NEEDED | grep -Eq '$gl_libs'" ;;
  esac
done

# The GL libraries are there (so that hiding them means something) and the audit library hides
# them: the same run that draws without it fails with it.
"$fx9" run effects/grey.fx -o "$tmp/seen.png" >/dev/null 2>&1
check "fx9 run draws here when nothing is hidden" test -f "$tmp/seen.png"

# The compiler commands with no GL to be found.
no_gl "$fx9" --version >"$tmp/out" 2>&1
check "no GL: fx9 --version" grep -q '^fx9 ' "$tmp/out"
no_gl "$fx9" --help >"$tmp/help" 2>&1
check "no GL: fx9 --help lists every subcommand" bash -c "grep -q '^  check ' '$tmp/help' && grep -q '^  run ' '$tmp/help'"
no_gl "$fx9" check effects >"$tmp/out" 2>&1
rc=$?
check "no GL: fx9 check of the bundled effects (empty cache: every stage compiled) exits 0" test $rc -eq 0
check "no GL: and says they are clean" grep -Eq '^([0-9]+) of \1 effects clean' "$tmp/out"
no_gl "$fx9" check effects/harris.fx >"$tmp/out" 2>&1
check "no GL: fx9 check from the cache" test $? -eq 0
no_gl "$fx9" check tests/fx/errors/unknown_render_state.fx >"$tmp/out" 2>&1
check "no GL: fx9 check of a broken effect exits 1 with a located error" \
  bash -c "test $? -eq 1 && grep -q 'unknown_render_state.fx:[0-9]*:[0-9]*: error' '$tmp/out'"
no_gl "$fx9" translate effects/grey.fx >"$tmp/out" 2>&1
check "no GL: fx9 translate prints GLSL" bash -c "test $? -eq 0 && grep -q '#version 450' '$tmp/out'"
no_gl "$fx9" translate effects/gaussian.fx --target es300 -o "$tmp/es" >/dev/null 2>&1
check "no GL: fx9 translate --target es300 writes files" bash -c "ls '$tmp/es' | grep -q '\.frag\.es300$'"
no_gl "$fx9" disasm tests/fx/binary/grey.pso >"$tmp/out" 2>&1
check "no GL: fx9 disasm" bash -c "test $? -eq 0 && grep -q 'ps_2_0' '$tmp/out'"

# The commands that draw say what is missing, exit 1 and write nothing.
no_gl "$fx9" run effects/grey.fx -o "$tmp/none.png" >"$tmp/out" 2>&1
rc=$?
check "no GL: fx9 run exits 1" test $rc -eq 1
check "no GL: fx9 run says a library is missing" grep -q 'fx9: error: fx9 run could not start .*a library it needs is missing' "$tmp/out"
check "no GL: fx9 run writes nothing" test ! -e "$tmp/none.png"
LD_AUDIT=$hide FX9_HIDE=libOSMesa.so "$fx9" run effects/grey.fx -o "$tmp/none.png" >"$tmp/out" 2>&1
rc=$?
check "no OSMesa: fx9 run exits 1" test $rc -eq 1
check "no OSMesa: the error names libOSMesa.so.8 and its Debian package" \
  grep -q 'OSMesa is not available: cannot load libOSMesa.so.8.*install the Debian package libosmesa6' "$tmp/out"
check "no OSMesa: fx9 run writes nothing" test ! -e "$tmp/none.png"
LD_AUDIT=$hide FX9_HIDE=libEGL.so "$fx9" run effects/grey.fx --device egl -o "$tmp/none.png" >"$tmp/out" 2>&1
rc=$?
check "no EGL: fx9 run --device egl exits 1, naming libEGL.so.1 and libegl1" \
  bash -c "test $rc -eq 1 && grep -q 'EGL is not available: cannot load libEGL.so.1.*libegl1' '$tmp/out'"

# Without the GL tools installed beside it, a drawing command says so.
mkdir -p "$tmp/bin"
cp "$fx9" "$tmp/bin/fx9"
"$tmp/bin/fx9" run effects/grey.fx -o "$tmp/none.png" >"$tmp/out" 2>&1
rc=$?
check "fx9 alone: fx9 run exits 1, saying the GL tools are not installed" \
  bash -c "test $rc -eq 1 && grep -q 'fx9 run draws with OpenGL, in fx9.s GL tools, which are not installed' '$tmp/out'"
"$tmp/bin/fx9" check effects/grey.fx >/dev/null 2>&1
check "fx9 alone: fx9 check works" test $? -eq 0

# The front end's list of the drawing commands is the GL tools' own, and their options are.
sub() { sed -n '/^Subcommands:/,$p' | grep '^  [a-z]'; }
"$fx9" --help | sub >"$tmp/front"
"$fx9_gl" --help | sub >"$tmp/gl"
check "fx9 --help describes each drawing command as the GL tools do" bash -c "grep -Fxf '$tmp/gl' '$tmp/front' | cmp -s - '$tmp/gl'"
"$fx9" run --help >"$tmp/out" 2>&1
check "fx9 run --help is the GL tools' help of run" bash -c "grep -q -- '--tex' '$tmp/out' && grep -q 'fx9 run' '$tmp/out'"

echo "no-GL checks: $passed passed, $failed failed"
exit $((failed > 0))
