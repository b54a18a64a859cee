#!/usr/bin/env bash
# End-to-end checks of the fx9 command line: exit codes, located errors, atomic output.
# Run by ctest with FX9 pointing at the binary and the source tree as working directory.
set -u
fx9=${FX9:?FX9 must name the fx9 binary}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME="$tmp/cache"  # fx9 check's on-disk cache stays inside the test
passed=0
failed=0

check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $name"
  fi
}

"$fx9" translate effects/grey.fx >"$tmp/out" 2>"$tmp/err"
check "translate exits 0" test $? -eq 0
check "translate prints GLSL" grep -q "#version 450" "$tmp/out"
check "translate names the pass" grep -q "technique aLive_GreyConversion, pass P0: pixel (ps_3_0 ps_greyConversion)" "$tmp/out"

"$fx9" translate effects/gaussian.fx -t aLive_VerticalConvolution --json >"$tmp/json" 2>&1
check "--json exits 0" test $? -eq 0
check "--json has reflection" grep -q '"uniform_block"' "$tmp/json"
check "-t selects one technique" bash -c "! grep -q aLive_HorizontalConvolution '$tmp/json'"

"$fx9" translate effects/grey.fx --ast >"$tmp/ast"
check "--ast dumps the effect" grep -q "technique aLive_GreyConversion" "$tmp/ast"

"$fx9" translate effects/rectify.fx -o "$tmp/glsl" >/dev/null
check "-o writes the files" test -f "$tmp/glsl/rectify.aLive_Rectification.P0.frag" -a -f "$tmp/glsl/rectify.json"

"$fx9" check tests/fx/errors/unknown_render_state.fx >"$tmp/out" 2>"$tmp/err"
check "check exits 1 on errors" test $? -eq 1
check "errors are file:line:col" grep -q "^tests/fx/errors/unknown_render_state.fx:7:9: error: unknown state 'CulMode'; did you mean 'CullMode'?" "$tmp/err"
check "errors show a caret line" grep -qx "            ^" "$tmp/err"

"$fx9" check tests/fx/errors/error_in_include.fx 2>"$tmp/err" >/dev/null
check "errors in includes land in the include" grep -q "^tests/fx/errors/error_in_include.fxh:4:16: error: 'undefined_gain': unknown variable" "$tmp/err"

mkdir -p "$tmp/bad"
"$fx9" translate tests/fx/errors/hlsl_wrong_call.fx -o "$tmp/bad" >/dev/null 2>&1
check "a failed translate exits 1" test $? -eq 1
check "a failed translate writes nothing" test -z "$(ls -A "$tmp/bad")"

# A file of shaders without a technique is checked as fx9 run draws it: main() as ps_3_0.
printf 'sampler s0 : register(s0);\nfloat4 main(float2 t : TEXCOORD0) : COLOR { return tex2D(s0, t).bgra; }\n' >"$tmp/swap.fx"
printf 'float4 main(float2 t : TEXCOORD0) : COLOR { return undefined_gain * t.xyxy; }\n' >"$tmp/shader_bad.fx"
"$fx9" check "$tmp/swap.fx" >"$tmp/out" 2>"$tmp/err"
check "check of a technique-less shader exits 0" test $? -eq 0
check "check says it checked main() as ps_3_0" grep -q "no technique: main() checked as a ps_3_0 pixel shader" "$tmp/err"
check "check counts it as one technique" grep -q "1 of 1 techniques valid" "$tmp/out"
"$fx9" check "$tmp/shader_bad.fx" >/dev/null 2>"$tmp/err"
check "check finds the error in a technique-less shader" \
  bash -c "test $? -eq 1 && grep -q \"shader_bad.fx:1:52: error: 'undefined_gain': unknown variable\" '$tmp/err'"

"$fx9" check no/such/file.fx >/dev/null 2>"$tmp/err"
check "a missing file exits 2" test $? -eq 2
check "a missing file is named" grep -q "cannot read effect file 'no/such/file.fx'" "$tmp/err"

"$fx9" translate effects/grey.fx -t NoSuchTechnique >/dev/null 2>"$tmp/err"
check "an unknown technique exits 1" test $? -eq 1
check "an unknown technique is named" grep -q "no technique named 'NoSuchTechnique'" "$tmp/err"

"$fx9" check tests/fx/errors/error_directive.fx -D QUALITY=2 >/dev/null 2>&1
check "-D defines reach #if" test $? -eq 0

# Many effects at once: files and folders, a closing count, JSON, parallel jobs, the cache.
"$fx9" check effects tests/fx/compat/bom.fx -j 2 >"$tmp/out" 2>"$tmp/err"
check "check of a folder and a file exits 0" test $? -eq 0
check "check closes with N of M effects clean" grep -qx "11 of 11 effects clean" "$tmp/out"
check "check of a folder finds the .fx files" grep -q "^effects/harris.fx: 2 of 2 techniques valid, 0 errors" "$tmp/out"
check "the cache holds the compiled stages" test -n "$(ls -A "$tmp/cache/fx9")"
"$fx9" check tests/fx/compat/bom.fx tests/fx/errors/unknown_render_state.fx --json >"$tmp/json" 2>"$tmp/err"
check "check --json with a bad effect exits 1" test $? -eq 1
check "check --json is JSON with per-file results" python3 -c "
import json, sys
d = json.load(open('$tmp/json'))
assert d['total'] == 2 and d['clean'] == 1, d
ok, bad = d['files']
assert ok['clean'] and ok['techniques'][0]['valid'] and ok['techniques'][0]['passes'][0]['pixel']['profile'] == 'ps_2_0'
e = bad['diagnostics'][0]
assert (e['severity'], e['line'], e['column']) == ('error', 7, 9), e
"
"$fx9" check "$tmp/nothing-here" >/dev/null 2>"$tmp/err"
check "check of a missing folder exits 2" test $? -eq 2

# Stand-alone shaders, as fxc /T /E compiles them.
"$fx9" check --profile ps_2_0 --entry main tests/fx/standalone/blur.hlsl >"$tmp/out" 2>"$tmp/err"
check "check --profile --entry compiles a stand-alone shader" test $? -eq 0
"$fx9" check /T vs_2_0 /E VSMain tests/fx/standalone/transform.vsh >/dev/null 2>&1
check "fxc's /T /E spellings work" test $? -eq 0
"$fx9" check /Tvs_2_0 /EVSMain tests/fx/standalone/transform.vsh >/dev/null 2>&1
check "fxc's joined /Tvs_2_0 /EVSMain spellings work" test $? -eq 0
"$fx9" check --profile vs_2_0 --entry Nope tests/fx/standalone/transform.vsh >/dev/null 2>"$tmp/err"
check "a missing entry point exits 1" test $? -eq 1
check "a missing entry point is named" grep -q "unknown function 'Nope'" "$tmp/err"
"$fx9" translate --profile ps_2_0 tests/fx/standalone/blur.hlsl >"$tmp/out" 2>&1
check "translate of a stand-alone shader prints GLSL" grep -q "#version 450" "$tmp/out"
"$fx9" check --profile ps_3_0 tests/fx/standalone >"$tmp/out" 2>&1
check "check of a folder of shaders finds .hlsl and .vsh" grep -q "tests/fx/standalone/transform.vsh" "$tmp/out"

# Samplers bound by register read the device's texture stage: --tex s0=... or the sampler name.
"$fx9" run tests/fx/compat/spritebatch_register.fx --tex s0=data/left01.jpg -o "$tmp/s0.png" 2>"$tmp/err"
check "run --tex s0= binds the sampler stage" test $? -eq 0 -a -s "$tmp/s0.png"
"$fx9" run tests/fx/compat/spritebatch_register.fx --tex TextureSampler=data/left01.jpg -o "$tmp/s0b.png" 2>"$tmp/err"
check "run --tex SAMPLER= binds the same stage" cmp -s "$tmp/s0.png" "$tmp/s0b.png"
# A stage no file is given for reads the default picture (a post effect shows what it does), said.
"$fx9" run tests/fx/compat/spritebatch_register.fx --size 4x4 -o "$tmp/s0c.png" 2>"$tmp/err"
check "run without the stage's image draws" test $? -eq 0 -a -s "$tmp/s0c.png"
check "run names the stage that got the default picture" grep -q "texture 's0' (sampled through TextureSampler) has no file" "$tmp/err"

"$fx9" frobnicate >/dev/null 2>&1
check "an unknown subcommand exits 2" test $? -eq 2

# fx9 run: renders, and on any bad input exits 1 and writes nothing.
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg -o "$tmp/grey.png" 2>"$tmp/err"
check "run exits 0" test $? -eq 0
check "run writes the image" test -s "$tmp/grey.png"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg --size 32x16 -o "$tmp/small.pfm" --format R32F 2>/dev/null
check "run --size/--format" test "$(head -c 2 "$tmp/small.pfm")" = "Pf"
"$fx9" run effects/grey.fx --tex nosuch=data/left01.jpg -o "$tmp/x1.png" 2>"$tmp/err"
check "run: unknown parameter exits 1" test $? -eq 1
check "run: unknown parameter is named" grep -q "no texture parameter, sampler or sampler stage (s0..s15) named 'nosuch'" "$tmp/err"
"$fx9" run effects/grey.fx --tex inputImage=no/such.png -o "$tmp/x2.png" 2>"$tmp/err"
check "run: unreadable image exits 1" test $? -eq 1
check "run: unreadable image is named" grep -q "cannot open 'no/such.png'" "$tmp/err"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg --set imageSize=abc -o "$tmp/x3.png" 2>"$tmp/err"
check "run: a bad value exits 1" test $? -eq 1
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg --set inputImage=1 -o "$tmp/x4.png" 2>"$tmp/err"
check "run: a value for a texture is refused" grep -q "not a numeric value" "$tmp/err"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg -t Nope -o "$tmp/x5.png" 2>"$tmp/err"
check "run: unknown technique is named" grep -q "no technique named 'Nope'" "$tmp/err"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg --format Q8 -o "$tmp/x6.png" 2>"$tmp/err"
check "run: unknown format is named" grep -q "unknown format 'Q8'" "$tmp/err"
"$fx9" run tests/fx/errors/hlsl_wrong_call.fx --size 4x4 -o "$tmp/x7.png" 2>"$tmp/err"
check "run: effect errors are located" grep -q "hlsl_wrong_call.fx:5:27: error" "$tmp/err"
"$fx9" run effects/grey.fx --size 8x8 -o "$tmp/x8.png" 2>"$tmp/err"
check "run: a texture whose file is missing gets the placeholder, and a warning naming the file" \
  grep -q "grey.fx: warning: texture 'inputImage': file 'input.png' not found" "$tmp/err"
check "run: nothing written on failure" test ! -e "$tmp/x1.png" -a ! -e "$tmp/x2.png" -a ! -e "$tmp/x3.png" -a ! -e "$tmp/x4.png" -a ! -e "$tmp/x5.png" -a ! -e "$tmp/x6.png" -a ! -e "$tmp/x7.png"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg --device egl -o "$tmp/egl.png" 2>"$tmp/err"
check "run --device egl" test -s "$tmp/egl.png"
check "osmesa and egl agree" cmp -s "$tmp/grey.png" "$tmp/egl.png"

# Material effects on a mesh with nothing else given; bad meshes and scripts exit 1, write nothing.
"$fx9" run tests/scene/effects/fxc_phong_material.fx --mesh teapot --size 64x48 --bindings -o "$tmp/teapot.png" >"$tmp/out" 2>"$tmp/err"
check "run --mesh teapot draws a material" test $? -eq 0 -a -s "$tmp/teapot.png"
check "run --bindings names what the semantics bound" grep -q "WvpXf .*<- WorldViewProjection (semantic WorldViewProjection)" "$tmp/out"
printf 'xof 0303txt 0032\nMesh broken { 3; 0.0; 1.0 ;\n' >"$tmp/broken.x"
"$fx9" run tests/scene/effects/fxc_phong_material.fx --mesh "$tmp/broken.x" -o "$tmp/m1.png" 2>"$tmp/err"
check "run: a mesh file that does not parse exits 1, named" bash -c "test $? -eq 1 && grep -q 'broken.x' '$tmp/err'"
"$fx9" run tests/scene/effects/fxc_phong_material.fx --mesh nosuch.obj -o "$tmp/m2.png" 2>"$tmp/err"
check "run: a missing mesh file exits 1" test $? -eq 1
"$fx9" run tests/scene/effects/bad_pass.fx -o "$tmp/m3.png" 2>"$tmp/err"
check "run: a script naming a missing pass is a located error" bash -c "test $? -eq 1 && grep -q 'bad_pass.fx:13:27: error' '$tmp/err'"
check "run: nothing written for bad meshes and scripts" test ! -e "$tmp/m1.png" -a ! -e "$tmp/m2.png" -a ! -e "$tmp/m3.png"
printf 'sampler s0 : register(s0);\nfloat4 p0 : register(c0);\nfloat4 main(float2 uv : TEXCOORD0) : COLOR { return float4(p0.xy / 1000.0, tex2D(s0, uv).g, 1); }\n' >"$tmp/mpc.hlsl"
"$fx9" run "$tmp/mpc.hlsl" --size 8x4 --format A32B32G32R32F -o "$tmp/mpc.pfm" 2>"$tmp/err"
check "run: a video player's shader gets MPC-HC's registers (c0 = width, height)" \
  bash -c "grep -q \"MPC-HC's registers\" '$tmp/err' && test -s '$tmp/mpc.pfm'"

# calibrate: three real pairs (enough for a calibration), a corner file round trip, errors.
pairs="data/left01.jpg data/right01.jpg data/left03.jpg data/right03.jpg data/left05.jpg data/right05.jpg"
"$fx9" calibrate $pairs --check -o "$tmp/stereo.xml" --write-corners "$tmp/corners.txt" \
  --set-args "$tmp/cam" >"$tmp/out" 2>"$tmp/err"
check "calibrate exits 0" test $? -eq 0
check "calibrate writes the calibration" grep -q '<M1 type_id="opencv-matrix">' "$tmp/stereo.xml"
check "calibrate --check prints the residuals" grep -q "rectified vertical disparity: mean 0\.[0-4]" "$tmp/out"
check "calibrate writes the effect's --set options" grep -q -- "--set rectifiedToOriginal=" "$tmp/cam1.args"
"$fx9" calibrate --corners "$tmp/corners.txt" --check --calibration "$tmp/stereo.xml" >"$tmp/out2" 2>&1
check "calibrate --check on a file" grep -q "epipolar distance: mean 0\.[0-4]" "$tmp/out2"
"$fx9" run effects/rectify.fx -t aLive_UndistortRectify --tex inputImage=data/left01.jpg \
  $(cat "$tmp/cam1.args") -o "$tmp/rectified.png" 2>"$tmp/err"
check "run takes the calibration's --set options" test -s "$tmp/rectified.png"
"$fx9" run effects/grey.fx --tex inputImage=data/aloeL.jpg --size 640x480 -o "$tmp/noboard.png" 2>/dev/null
"$fx9" calibrate data/left01.jpg data/right01.jpg "$tmp/noboard.png" data/right02.jpg -o "$tmp/c1.xml" >"$tmp/out" 2>"$tmp/err"
check "calibrate: too few views exits 1" test $? -eq 1
check "calibrate: unusable views are reported" grep -q "view noboard.png + right02.jpg: skipped (noboard.png: no 9x6 chessboard" "$tmp/out"
printf 'fx9-corners 1\nboard 9 6 25\nimage-size 640 480\nview a b\n1 2 3\n' >"$tmp/bad.txt"
"$fx9" calibrate --corners "$tmp/bad.txt" -o "$tmp/c2.xml" 2>"$tmp/err"
check "calibrate: a bad corner file is a located error" grep -q "bad.txt:5: error: expected four numbers" "$tmp/err"
"$fx9" calibrate data/left01.jpg -o "$tmp/c3.xml" 2>"$tmp/err"
check "calibrate: odd image count is an error" grep -q "images come in pairs" "$tmp/err"
check "calibrate: nothing written on failure" test ! -e "$tmp/c1.xml" -a ! -e "$tmp/c2.xml" -a ! -e "$tmp/c3.xml"

# corners: a white square on black has its four corners near (15.5, 15.5) .. (47.5, 47.5).
zeros() { head -c "$1" /dev/zero; }
ones() { head -c "$1" /dev/zero | tr '\0' '\377'; }
{
  printf 'P5\n64 64\n255\n'
  zeros $((16 * 64))
  for _ in $(seq 16 47); do zeros 16; ones 32; zeros 16; done
  zeros $((16 * 64))
} >"$tmp/square.pgm"
"$fx9" corners "$tmp/square.pgm" --subpixel --threshold 1e-4 -o "$tmp/corners.txt" --overlay "$tmp/overlay.png" 2>"$tmp/err"
check "corners exits 0" test $? -eq 0
check "corners finds the square's four corners" test "$(grep -vc '^#' "$tmp/corners.txt")" -eq 4
check "each corner is within 1.5 px of the square's" awk '!/^#/ {
  ok = 0
  for (cx = 15.5; cx <= 47.5; cx += 32) for (cy = 15.5; cy <= 47.5; cy += 32)
    if (($1 - cx) ^ 2 + ($2 - cy) ^ 2 <= 2.25) ok = 1
  if (!ok) bad = 1
} END { exit bad }' "$tmp/corners.txt"
check "corners writes the overlay" test -s "$tmp/overlay.png"
check "corners reports the count" grep -q "fx9: 4 corners" "$tmp/err"
"$fx9" corners "$tmp/square.pgm" --nms rect --radius 3 -o "$tmp/rect.txt" 2>/dev/null
check "corners --nms rect runs" test -s "$tmp/rect.txt"
"$fx9" corners data/left01.jpg -o "$tmp/exact.txt" 2>/dev/null
"$fx9" corners data/left01.jpg --gaussian bilinear -o "$tmp/paired.txt" 2>/dev/null
check "corners --gaussian bilinear finds the exact pass's corners" \
  diff <(awk '!/^#/ {print $1, $2}' "$tmp/exact.txt" | sort) <(awk '!/^#/ {print $1, $2}' "$tmp/paired.txt" | sort)
"$fx9" corners "$tmp/missing.png" -o "$tmp/none.txt" 2>"$tmp/err"
check "corners: a missing image exits 1" test $? -eq 1
"$fx9" corners "$tmp/square.pgm" --nms diamond -o "$tmp/none.txt" 2>"$tmp/err"
check "corners: a bad --nms is an error" grep -q "takes circle or rect" "$tmp/err"
"$fx9" corners "$tmp/square.pgm" --size 99999x64 -o "$tmp/none.txt" 2>"$tmp/err"
check "corners: an oversized --size says the limit" grep -q "sides of 1..16384" "$tmp/err"
check "corners: nothing written on failure" test ! -e "$tmp/none.txt"

# preprocess: with no images it calibrates the bundled pairs and rectifies pair 01.
"$fx9" preprocess -o "$tmp/pre" >"$tmp/out" 2>"$tmp/err"
check "preprocess (bundled) exits 0" test $? -eq 0
check "preprocess writes the calibration, both images and the proof" \
  test -s "$tmp/pre/stereo_calibration.xml" -a -s "$tmp/pre/left_rect.png" -a -s "$tmp/pre/right_rect.png" -a -s "$tmp/pre/proof.png"
check "preprocess prints the rows' vertical disparity, median under 0.5 px" \
  awk '/^rows:/ { for (i = 1; i < NF; ++i) if ($i == "median") m = $(i + 1); found = 1 } END { exit !(found && m < 0.5) }' "$tmp/out"
calib=$tmp/pre/stereo_calibration.xml
"$fx9" preprocess --calib "$calib" data/left02.jpg data/right02.jpg -o "$tmp/map" --map --no-proof --time 2>"$tmp/err" >/dev/null
check "preprocess --map --time exits 0" test $? -eq 0
check "preprocess --no-proof writes no proof" test -s "$tmp/map/left_rect.png" -a ! -e "$tmp/map/proof.png"
check "preprocess --time prints the GPU time and pairs/s" grep -q "aLive_MapRectify: .* ms per image (GPU timer query" "$tmp/err"

# A numbered sequence: sliced runs write exactly what the whole run writes.
mkdir -p "$tmp/seq"
n=0
for id in 01 02 03; do
  ln -s "$PWD/data/left$id.jpg" "$tmp/seq/left_$n.jpg"
  ln -s "$PWD/data/right$id.jpg" "$tmp/seq/right_$n.jpg"
  n=$((n + 1))
done
"$fx9" preprocess --calib "$calib" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/whole" 2>/dev/null
check "preprocess of a sequence exits 0" test $? -eq 0
check "preprocess names frames by number" test -s "$tmp/whole/left_rect_000002.png" -a -s "$tmp/whole/right_rect_000000.png"
"$fx9" preprocess --calib "$calib" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/sliced" --frames 0:2 2>/dev/null &&
  "$fx9" preprocess --calib "$calib" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/sliced" --frames 2: 2>/dev/null
check "sliced runs exit 0" test $? -eq 0
check "sliced runs write what the whole run writes" diff -r "$tmp/whole" "$tmp/sliced"
"$fx9" preprocess --calib "$calib" "$tmp/seq" "$tmp/seq" -o "$tmp/none" --frames 7: 2>"$tmp/err"
check "preprocess: --frames beyond the sequence is an error" grep -q "selects none of the 6 frames" "$tmp/err"

# Bad input: a clear error, a non-zero exit, no half-written files.
rm "$tmp/seq/right_1.jpg"
"$fx9" preprocess --calib "$calib" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/gap" 2>"$tmp/err"
check "preprocess: a missing frame exits 1" test $? -eq 1
check "preprocess: a missing frame is named" grep -q "misses frame 1: no $tmp/seq/right_1.jpg" "$tmp/err"
check "preprocess: nothing written for a broken sequence" test -z "$(ls -A "$tmp/gap" 2>/dev/null)"
ln -s "$PWD/data/right02.jpg" "$tmp/seq/right_1.jpg"
rm "$tmp/seq/left_1.jpg"
head -c 20000 data/left02.jpg >"$tmp/seq/left_1.jpg"
"$fx9" preprocess --calib "$calib" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/cutseq" 2>"$tmp/err"
check "preprocess: a truncated frame exits 1" test $? -eq 1
check "preprocess: a truncated frame is named" grep -q "left_1.jpg' is not a readable JPEG" "$tmp/err"
check "preprocess: frames before it are whole, the failed one leaves nothing" \
  test -s "$tmp/cutseq/left_rect_000000.png" -a ! -e "$tmp/cutseq/left_rect_000001.png" -a ! -e "$tmp/cutseq/right_rect_000001.png"
"$fx9" preprocess --calib "$calib" data/aloeL.jpg data/aloeR.jpg -o "$tmp/size" 2>"$tmp/err"
check "preprocess: an image of another size than the calibration's is an error" \
  grep -q "aloeL.jpg: .*, the calibration is for 640x480 (--scale resamples to its size)" "$tmp/err"
check "preprocess: nothing written for a size mismatch" test -z "$(ls -A "$tmp/size" 2>/dev/null)"
"$fx9" preprocess --calib "$tmp/corners.txt" data/left01.jpg data/right01.jpg -o "$tmp/badcal" 2>"$tmp/err"
check "preprocess: a file that is no calibration is a located error" grep -q "corners.txt:1: error:" "$tmp/err"
"$fx9" preprocess --calib "$calib" data/left01.jpg data/right01.jpg -o /proc/fx9-cannot-write 2>"$tmp/err"
check "preprocess: an output folder that cannot be made is an error" grep -q "cannot create the output folder" "$tmp/err"
"$fx9" preprocess --calib "$calib" data/left01.jpg data/right01.jpg -o "$tmp/x" --map --two-pass 2>"$tmp/err"
check "preprocess: two ways at once is an error" grep -q "exclude each other" "$tmp/err"
"$fx9" preprocess --calib "$calib" data/left01.jpg data/right01.jpg -o "$tmp/x" --alpha 1.5 2>"$tmp/err"
check "preprocess: --alpha beyond 0..1 is an error" grep -q "alpha takes 0..1" "$tmp/err"
"$fx9" preprocess --calib "$calib" data/left01.jpg data/right01.jpg -o "$tmp/alpha" --alpha 1 --no-proof 2>/dev/null
check "preprocess --alpha 1 runs" test -s "$tmp/alpha/right_rect.png"

# stereo: a colour-mapped disparity with a legend, scored against the ground truth.
"$fx9" stereo data/aloeL.jpg data/aloeR.jpg --size 214x185 --disparities 36 -o "$tmp/disp.png" --colormap \
  --raw "$tmp/disp.pfm" --gt data/aloeGT.png >"$tmp/out" 2>"$tmp/err"
check "stereo exits 0" test $? -eq 0
check "stereo writes the picture and the raw floats" test -s "$tmp/disp.png" -a -s "$tmp/disp.pfm"
check "stereo --gt prints the bad-pixel rates" grep -q "^bad pixels (error > 1 px): .* %, (> 2 px): " "$tmp/out"
"$fx9" stereo data/aloeL.jpg data/left01.jpg --disparities 16 -o "$tmp/none.png" 2>"$tmp/err"
check "stereo: a pair of two sizes is an error" grep -q "a rectified pair has one size" "$tmp/err"
"$fx9" stereo data/aloeL.jpg data/aloeR.jpg --size 64x48 --disparities 0 -o "$tmp/none.png" 2>"$tmp/err"
check "stereo: --disparities 0 is an error" grep -q "disparities must lie in 1..63" "$tmp/err"
"$fx9" stereo data/aloeL.jpg data/aloeR.jpg --size 64x48 --disparities 64 -o "$tmp/none.png" 2>"$tmp/err"
check "stereo: disparities beyond the width are an error" grep -q "64 pixels wide), got 64" "$tmp/err"
check "stereo: nothing written on failure" test ! -e "$tmp/none.png"

"$fx9" synthesize data/aloeL.jpg data/aloeR.jpg --size 214x185 --disparities 36 --alpha 1 --from left \
  --reference data/aloeR.jpg -o "$tmp/view.png" >"$tmp/out" 2>"$tmp/err"
check "synthesize exits 0" test $? -eq 0
check "synthesize writes the view" test -s "$tmp/view.png"
check "synthesize --reference prints the PSNR" grep -q "^PSNR against data/aloeR.jpg: .* dB" "$tmp/out"
"$fx9" synthesize data/aloeL.jpg data/aloeR.jpg --size 64x48 --disparities 16 --alpha 1.5 -o "$tmp/none.png" 2>"$tmp/err"
check "synthesize: --alpha beyond 0..1 is an error" grep -q "alpha takes 0..1" "$tmp/err"
check "synthesize: nothing written on failure" test ! -e "$tmp/none.png"

# translate --target: every bundled effect for every target, each output compiled by the
# reference tools (glslangValidator for GLSL, GLSL ES and HLSL, spirv-val for Vulkan SPIR-V);
# MSL checked for its entry points, argument indices and the varyings' shared locations.
# GLSL ES 1.00 has no unsigned integers, which bool parameters become in a uniform block
# (harris.fx, harris_pipeline.fx, synthesis.fx), nor integer min() (stereo.fx's winner passes):
# those get a clear error instead, fx9 having compiled what SPIRV-Cross emitted.
es100_inexpressible="effects/harris.fx effects/harris_pipeline.fx effects/synthesis.fx effects/stereo.fx"
targets_ok=1
for target in glsl330 es300 es100 spirv msl hlsl; do
  for effect in effects/*.fx; do
    if [ $target = es100 ] && [[ " $es100_inexpressible " == *" $effect "* ]]; then continue; fi
    "$fx9" translate "$effect" -I effects --target "$target" -o "$tmp/targets/$target" >/dev/null 2>"$tmp/err" ||
      { echo "  translate --target $target $effect failed: $(head -3 "$tmp/err")"; targets_ok=0; }
  done
done
check "translate --target: every bundled effect for every target" test $targets_ok -eq 1
"$fx9" translate effects/harris.fx -I effects --target es100 -o "$tmp/targets/none" >/dev/null 2>"$tmp/err"
check "translate --target es100: what ES 1.00 cannot express is an error naming the stage" \
  grep -q "technique 'aLive_Cornerness' pass 'P0' vertex stage: SPIRV-Cross cannot express this stage in es100: Unsigned integers" "$tmp/err"
check "translate --target: nothing written for a failed effect" test ! -e "$tmp/targets/none"
validate_all() {  # validate_all DIR SUFFIX COMMAND... (the stage and file appended)
  local dir=$1 suffix=$2 bad=0 n=0
  shift 2
  for f in "$dir"/*"$suffix"; do
    local stage=frag
    case "$f" in *.vert.*) stage=vert ;; esac
    n=$((n + 1))
    "$@" "$stage" "$f" >"$tmp/val" 2>&1 || { echo "  $f: $(head -3 "$tmp/val")"; bad=1; }
  done
  [ $n -gt 0 ] && [ $bad -eq 0 ]
}
glsl_check() { glslangValidator -S "$1" "$2"; }
hlsl_check() { glslangValidator -D -V -S "$1" -e main -o /dev/null "$2"; }
spirv_check() { spirv-val --target-env vulkan1.0 "$2"; }
check "translate --target glsl330: glslangValidator compiles every stage" validate_all "$tmp/targets/glsl330" .glsl330 glsl_check
check "translate --target es300: glslangValidator compiles every stage" validate_all "$tmp/targets/es300" .es300 glsl_check
check "translate --target es100: glslangValidator compiles every stage" validate_all "$tmp/targets/es100" .es100 glsl_check
check "translate --target hlsl: glslang's HLSL front end compiles every stage" validate_all "$tmp/targets/hlsl" .hlsl hlsl_check
check "translate --target spirv: spirv-val accepts every module for Vulkan 1.0" validate_all "$tmp/targets/spirv" .spv spirv_check
check "translate --target es300: the vertex stage flips y and remaps z itself" bash -c "grep -q 'gl_Position.y = -gl_Position.y' '$tmp/targets/es300/grey.aLive_GreyConversion.P0.vert.es300' && grep -q 'gl_Position.z = 2.0 \* gl_Position.z - gl_Position.w' '$tmp/targets/es300/grey.aLive_GreyConversion.P0.vert.es300'"
check "translate --target glsl330: the host's conventions head the file" grep -q "^// fx9 host: no glClipControl needed" "$tmp/targets/glsl330/grey.aLive_GreyConversion.P0.vert.glsl330"
check "translate --target msl: vertex and fragment entry points with argument indices" bash -c "grep -q '^vertex main0_out main0(' '$tmp/targets/msl/gaussian.aLive_HorizontalConvolution.P0.vert.metal' && grep -q '^fragment main0_out main0(.*\[\[buffer(0)\]\].*\[\[texture(0)\]\]' '$tmp/targets/msl/gaussian.aLive_HorizontalConvolution.P0.frag.metal'"
check "translate --target msl: both stages put TEXCOORD1 at the same location" bash -c "grep -q 'v_TEXCOORD1 \[\[user(locn1)\]\]' '$tmp/targets/msl/gaussian.aLive_HorizontalConvolution.P0.vert.metal' && grep -q 'v_TEXCOORD1 \[\[user(locn1)\]\]' '$tmp/targets/msl/gaussian.aLive_HorizontalConvolution.P0.frag.metal'"
check "translate --target hlsl: cbuffers at fx9's bindings" grep -q "cbuffer fx9_PSGlobals : register(b1)" "$tmp/targets/hlsl/gaussian.aLive_HorizontalConvolution.P0.frag.hlsl"
check "translate --target writes the host's conventions as JSON" python3 -c "
import json
d = json.load(open('$tmp/targets/spirv/grey.spirv.json'))
assert d['target'] == 'spirv' and d['passes'], d
assert any('negative' in c for c in d['passes'][0]['vertex']['host_conventions']), d
"
"$fx9" translate effects/grey.fx --target spirv >/dev/null 2>"$tmp/err"
check "translate --target spirv needs -o" grep -q "give -o DIR" "$tmp/err"
# --annotate: comments naming the .fx file and line, through #includes, for every target.
"$fx9" translate effects/rectify.fx -I effects -t aLive_UndistortRectify --annotate >"$tmp/out" 2>&1
check "translate --annotate names the lines of an #included file" grep -q "^ *// source: effects/undistort.fx:[0-9]" "$tmp/out"
check "translate --annotate names the effect's own lines" grep -q "^ *// source: effects/rectify.fx:[0-9]" "$tmp/out"
check "translate --annotate leaves no #line directive" bash -c "! grep -q '#line\|GL_GOOGLE_cpp_style' '$tmp/out'"
"$fx9" translate effects/rectify.fx -I effects -t aLive_UndistortRectify --annotate --target es300 -o "$tmp/annotated" >/dev/null 2>&1
check "translate --annotate --target es300 still compiles" bash -c "grep -q 'source: effects/undistort.fx' '$tmp/annotated/rectify.aLive_UndistortRectify.P0.frag.es300' && glslangValidator -S frag '$tmp/annotated/rectify.aLive_UndistortRectify.P0.frag.es300'"
"$fx9" translate effects/stereo.fx -I effects --target es100 -o "$tmp/targets/none" >/dev/null 2>"$tmp/err"
check "translate --target es100: output glslang rejects is an error, not a file" \
  grep -q "pass 'P0' pixel stage: .* does not compile (.*'min'" "$tmp/err"
"$fx9" translate effects/grey.fx --target glsl120 >/dev/null 2>"$tmp/err"
check "translate: an unknown --target is an error naming the targets" grep -q "expected glsl450|glsl330|es300|es100|spirv|msl|hlsl" "$tmp/err"

# bench: a smoke run at a tiny size; it runs and its JSON parses (never its speed).
"$fx9" bench --size 64x48 --runs 2 --warmup 0 --disparities 8 --calib "$calib" --json "$tmp/bench.json" \
  --plot "$tmp/bench.png" >"$tmp/out" 2>"$tmp/err"
check "bench exits 0" test $? -eq 0
check "bench prints the thesis's figures beside its own" grep -q "preprocessing stand-alone, fps .* 3691.0" "$tmp/out"
check "bench --json is JSON with every figure" python3 -c "
import json
d = json.load(open('$tmp/bench.json'))
names = [f['name'] for f in d['figures']]
assert 'copy floor' in names and 'pipeline with preprocessing' in names, names
assert d['size'] == [64, 48] and d['pipeline']['fps_with_preprocessing'] > 0, d
assert 'preprocessing, fused, hand-written GL' in names, names
r = d['against_fused']['preprocessing, fused, hand-written GL']
assert r['fx9_fused_over_this'] > 0 and r['max_levels_apart'] <= 1, r
"
check "bench --plot draws a PNG chart" python3 -c "
d = open('$tmp/bench.png', 'rb').read()
assert d[:8] == b'\\x89PNG\\r\\n\\x1a\\n' and len(d) > 10000, len(d)
"
PATH=/nonexistent "$fx9" bench --size 64x48 --disparities 8 --plot "$tmp/noplot.png" 2>"$tmp/err" >/dev/null
check "bench --plot without gnuplot is an error before the run" grep -q "needs gnuplot" "$tmp/err"
check "bench --plot without gnuplot writes nothing" test ! -e "$tmp/noplot.png"
"$fx9" bench --size 64x48 --runs 1 --warmup 0 --disparities 8 --calib "$calib" --compare "$tmp/bench.json" >"$tmp/out" 2>&1
check "bench --compare prints the change" grep -q "copy floor .* -> " "$tmp/out"
"$fx9" bench --device egl --size 64x48 --runs 1 --warmup 0 --disparities 8 --calib "$calib" --json "$tmp/egl.json" \
  >"$tmp/out" 2>&1
check "bench runs on EGL too" python3 -c "import json; assert json.load(open('$tmp/egl.json'))['device'].startswith('EGL')"
"$fx9" bench --size 64x48 --disparities 64 2>"$tmp/err" >/dev/null
check "bench: disparities beyond the width are an error" grep -q "disparities must lie in 1..63" "$tmp/err"

# A truncated JPEG is an error naming the file, and nothing is written.
head -c 20000 data/left01.jpg >"$tmp/cut.jpg"
"$fx9" run effects/grey.fx --tex inputImage="$tmp/cut.jpg" -o "$tmp/cut.png" 2>"$tmp/err"
check "run: a truncated JPEG exits 1" test $? -eq 1
check "run: a truncated JPEG names the file" grep -q "cut.jpg' is not a readable JPEG: Premature end of JPEG file" "$tmp/err"
check "run: nothing written for a truncated JPEG" test ! -e "$tmp/cut.png"

# Passes without HLSL: D3D9 assembly and the fixed-function pipeline.
"$fx9" run tests/fx/compat/asm_grey.fx --tex inputImage=data/left01.jpg -o "$tmp/grey_asm.png" 2>"$tmp/err"
check "run: a ps_1_1 assembly effect renders" test $? -eq 0 -a -s "$tmp/grey_asm.png"
"$fx9" run effects/grey.fx --tex inputImage=data/left01.jpg -o "$tmp/grey_hlsl.png" 2>>"$tmp/err"
check "run: assembly grey == the thesis's HLSL grey, byte for byte" cmp -s "$tmp/grey_asm.png" "$tmp/grey_hlsl.png"
"$fx9" check tests/fx/compat/fixed_function.fx >"$tmp/out" 2>&1
check "check: passes with a vertex shader and no pixel shader, and with neither" grep -q "5 of 5 techniques valid, 0 errors" "$tmp/out"
"$fx9" translate --hlsl tests/fx/compat/asm_sdk_style.fx >"$tmp/out" 2>&1
check "translate --hlsl shows the HLSL made of assembly" grep -q "void fx9asm0(" "$tmp/out"
"$fx9" translate --hlsl -t FixedFunctionLit tests/fx/compat/fixed_function.fx >"$tmp/out" 2>&1
check "translate --hlsl shows the fixed-function stages" grep -q "float4 fx9_tex0 = tex2D(fx9stage0" "$tmp/out"
check "translate --hlsl shows the lighting" grep -q "// light 1" "$tmp/out"
"$fx9" check tests/fx/standalone/asm_transform.vsh tests/fx/standalone/asm_modulate.psh >"$tmp/out" 2>&1
check "check: stand-alone .vsh/.psh assembly files compile" grep -q "2 of 2 effects clean" "$tmp/out"
"$fx9" check tests/fx/errors/asm_errors.fx >/dev/null 2>"$tmp/err"
check "check: malformed assembly exits 1" test $? -eq 1
check "check: assembly errors are file:line:col" grep -q "^tests/fx/errors/asm_errors.fx:8:13: error: unknown instruction 'mvo'" "$tmp/err"

# Compiled shaders and effects (tests/fx/binary/): recognised by magic, disassembled, run.
"$fx9" disasm tests/fx/binary/grey.pso >"$tmp/out" 2>&1
check "disasm: a ps_2_0 shader as assembly with its constant table" grep -q "^    dp3 r0, r0, c0$" "$tmp/out"
check "disasm: the constant table's registers" grep -q "inputImage   s0       1" "$tmp/out"
"$fx9" run tests/fx/binary/grey.pso --tex inputImage=data/left01.jpg -o "$tmp/grey_pso.png" 2>"$tmp/err"
check "run: ps_2_0 bytecode renders, its CTAB sampler named" test $? -eq 0 -a -s "$tmp/grey_pso.png"
check "run: bytecode grey == the thesis's HLSL grey, byte for byte" cmp -s "$tmp/grey_pso.png" "$tmp/grey_hlsl.png"
"$fx9" check tests/fx/binary/wine_shared_parameters.fxo >"$tmp/out" 2>&1
check "check: fxc's fx_2_0 blob" grep -q "1 of 1 techniques valid, 0 errors" "$tmp/out"
"$fx9" translate --json tests/fx/binary/wine_shared_parameters.fxo >"$tmp/out" 2>/dev/null
check "translate --json lists a binary's parameters" grep -q '"name": "arr2"' "$tmp/out"
"$fx9" check data/aloeL.jpg >/dev/null 2>"$tmp/err"
check "check: an image given as an effect exits 1" test $? -eq 1
check "check: ... saying what it is, not echoing it" grep -q "it looks like a JPEG image" "$tmp/err"
"$fx9" disasm effects/grey.fx >/dev/null 2>"$tmp/err"
check "disasm: effect source is not a binary (exit 1)" test $? -eq 1

echo "$passed passed, $failed failed"
test "$failed" -eq 0
