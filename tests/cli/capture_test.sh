#!/usr/bin/env bash
# fx9 capture end to end: two file: sources made here from the bundled chessboard pairs (raw GRAY8
# in Matroska, lossless, by gst-launch-1.0), rectified pairs equal to fx9 preprocess's on the same
# frames, the sync report (text and --json), a right camera shifted past the tolerance (gst:
# videotestsrc), two image-fed fake GenICam cameras as a synchronised rig, errors.
# Run by ctest with FX9 pointing at the binary and the source tree as working directory.
set -u
fx9=${FX9:?FX9 must name the fx9 binary}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}

# A calibration from three real pairs, as the CLI test makes one.
"$fx9" calibrate data/left01.jpg data/right01.jpg data/left03.jpg data/right03.jpg \
  data/left05.jpg data/right05.jpg -o "$tmp/rig.xml" >/dev/null 2>&1
check "calibrate writes the rig" test -s "$tmp/rig.xml"

# Frames 01..03 of each camera as a 10 fps video.
video() {  # video SIDE OUT
  gst-launch-1.0 -q multifilesrc location="data/$1%02d.jpg" start-index=1 stop-index=3 \
    caps=image/jpeg,framerate=10/1 ! jpegdec idct-method=islow ! videoconvert ! \
    video/x-raw,format=GRAY8 ! matroskamux ! filesink location="$2"
}
video left "$tmp/left.mkv"
video right "$tmp/right.mkv"
check "gst-launch-1.0 makes the test videos" test -s "$tmp/left.mkv" -a -s "$tmp/right.mkv"

"$fx9" capture --left "file:$tmp/left.mkv" --right "file:$tmp/right.mkv" --calib "$tmp/rig.xml" \
  -o "$tmp/cap" >"$tmp/out" 2>"$tmp/err"
check "capture exits 0" test $? -eq 0
check "capture writes three rectified pairs" \
  test -s "$tmp/cap/left_rect_000002.png" -a -s "$tmp/cap/right_rect_000002.png" -a ! -e "$tmp/cap/left_rect_000003.png"
check "capture reports three pairs kept, none dropped" grep -q "pairs kept: 3; dropped: 0" "$tmp/err"
check "capture says where the timestamps come from" grep -q "left camera clock, right camera clock" "$tmp/err"
check "capture writes pairs.csv with the PTS" grep -qx "1,100000000,100000000,0" "$tmp/cap/pairs.csv"
check "capture writes sync.json" grep -q '"pairs_kept": 3' "$tmp/cap/sync.json"

# The same frames through fx9 preprocess: the same rectified images, byte for byte.
mkdir -p "$tmp/seq"
for k in 1 2 3; do
  cp "data/left0$k.jpg" "$tmp/seq/left_$k.jpg"
  cp "data/right0$k.jpg" "$tmp/seq/right_$k.jpg"
done
"$fx9" preprocess --calib "$tmp/rig.xml" "$tmp/seq/left_%d.jpg" "$tmp/seq/right_%d.jpg" -o "$tmp/pre" 2>/dev/null
same=1
for k in 0 1 2; do
  for side in left right; do
    cmp -s "$tmp/cap/${side}_rect_00000$k.png" "$tmp/pre/${side}_rect_00000$((k + 1)).png" || same=0
  done
done
check "capture's rectified pairs equal fx9 preprocess's on the same frames" test $same -eq 1

# fx9 preprocess reads the videos too, frame n with frame n: the same files as from the JPEGs
# (numbered by position in the video), --frames slicing as for image sequences.
"$fx9" preprocess --calib "$tmp/rig.xml" "$tmp/left.mkv" "$tmp/right.mkv" -o "$tmp/vid" 2>"$tmp/err"
check "preprocess of two videos exits 0" test $? -eq 0
same=1
for k in 0 1 2; do
  for side in left right; do
    cmp -s "$tmp/vid/${side}_rect_00000$k.png" "$tmp/pre/${side}_rect_00000$((k + 1)).png" || same=0
  done
done
check "preprocess of the videos equals preprocess of their frames" test $same -eq 1
check "preprocess of the videos says three pairs" grep -q "3 stereo pairs" "$tmp/err"
"$fx9" preprocess --calib "$tmp/rig.xml" "file:$tmp/left.mkv" "file:$tmp/right.mkv" -o "$tmp/vslice" --frames 1:3 2>/dev/null
check "preprocess --frames 1:3 of videos writes frames 1 and 2 only" \
  test -s "$tmp/vslice/left_rect_000002.png" -a ! -e "$tmp/vslice/left_rect_000000.png" -a ! -e "$tmp/vslice/left_rect_000003.png"
check "a sliced video frame equals the whole run's" cmp -s "$tmp/vslice/right_rect_000001.png" "$tmp/vid/right_rect_000001.png"
"$fx9" preprocess --calib "$tmp/rig.xml" "$tmp/left.mkv" "$tmp/right.mkv" -o "$tmp/vnone" --frames 5: 2>"$tmp/err"
check "preprocess: --frames beyond the videos is an error" grep -q "selects none of the videos' 3 frames" "$tmp/err"
gst-launch-1.0 -q multifilesrc location="data/right%02d.jpg" start-index=1 stop-index=2 \
  caps=image/jpeg,framerate=10/1 ! jpegdec ! videoconvert ! video/x-raw,format=GRAY8 ! matroskamux ! \
  filesink location="$tmp/short.mkv"
"$fx9" preprocess --calib "$tmp/rig.xml" "$tmp/left.mkv" "$tmp/short.mkv" -o "$tmp/vshort" 2>"$tmp/err"
check "preprocess: videos of different lengths exit 1" test $? -eq 1
check "preprocess: the shorter video is named" grep -q "short.mkv ends after 2 frames" "$tmp/err"
"$fx9" preprocess --calib "$tmp/rig.xml" "$tmp/left.mkv" data/right01.jpg -o "$tmp/vmixed" 2>"$tmp/err"
check "preprocess: a video and an image is an error" grep -q "two videos or two image inputs" "$tmp/err"

# --json, --frames: the report on stdout.
"$fx9" capture --left "file:$tmp/left.mkv" --right "file:$tmp/right.mkv" --calib "$tmp/rig.xml" \
  --frames 2 --json >"$tmp/json" 2>"$tmp/err"
check "capture --frames 2 --json exits 0" test $? -eq 0
check "capture --json: two pairs, the reason" grep -q '"pairs_kept": 2.*"end": "2 pairs"' "$tmp/json"
check "capture --json: the latency of the pairs" grep -q '"latency_mean_ms": [0-9.]*[1-9]' "$tmp/json"

# The right camera 200 us late (videotestsrc's timestamp-offset shifts its PTS): every pair
# dropped and counted, none written; a wider --sync-us keeps them.
src="gst:videotestsrc num-buffers=3 pattern=checkers-8"
caps="! video/x-raw,width=640,height=480,framerate=10/1"
"$fx9" capture --left "$src $caps" --right "$src timestamp-offset=200000 $caps" --calib "$tmp/rig.xml" \
  -o "$tmp/late" --json >"$tmp/json" 2>"$tmp/err"
check "capture of a shifted pair exits 0" test $? -eq 0
check "capture: pairs 200 us apart are dropped and counted" \
  grep -q '"pairs_kept": 0, "pairs_dropped": 3, "pairs_beyond_tolerance": 3' "$tmp/json"
check "capture: no rectified pair written for dropped pairs" test ! -e "$tmp/late/left_rect_000000.png"
"$fx9" capture --left "$src $caps" --right "$src timestamp-offset=200000 $caps" --calib "$tmp/rig.xml" \
  --sync-us 250 --json >"$tmp/json" 2>"$tmp/err"
check "capture --sync-us 250 keeps them, skew 200 us" grep -q '"pairs_kept": 3.*"max_skew_us": 200' "$tmp/json"

# Two image-fed fake GenICam cameras (aravis:fake:IMAGES, in process): a synchronised rig, each
# frame stamped with the 100 ms instant it was made for and showing bundled pair k of that
# instant on both sides. Every pair kept with no skew, and each rectified pair equals fx9
# preprocess's of the bundled pair it shows.
"$fx9" capture --left "aravis:fake:data/left%02d.jpg" --right "aravis:fake:data/right%02d.jpg" \
  --fps 10 --frames 3 --calib "$tmp/rig.xml" -o "$tmp/fake" >"$tmp/out" 2>"$tmp/err"
rc=$?
if grep -q "built without Aravis" "$tmp/err"; then
  echo "capture CLI: built without Aravis: the fake-camera rig is not tried"
else
  check "capture of two fake cameras exits 0" test $rc -eq 0
  check "capture: the fake rig keeps three pairs with no skew" \
    grep -q '"pairs_kept": 3, "pairs_dropped": 0.*"max_skew_us": 0' "$tmp/fake/sync.json"
  same=1
  numbers=(01 02 03 04 05 06 07 08 09 11 12 13 14)
  for i in 0 1 2; do
    ns=$(sed -n "$((i + 2))p" "$tmp/fake/pairs.csv" | cut -d, -f2)
    n=${numbers[$(((ns / 100000000) % 13))]}
    "$fx9" preprocess --calib "$tmp/rig.xml" "data/left$n.jpg" "data/right$n.jpg" -o "$tmp/fpre$i" 2>/dev/null
    for side in left right; do
      cmp -s "$tmp/fake/${side}_rect_00000$i.png" "$tmp/fpre$i/${side}_rect.png" || same=0
    done
  done
  check "capture: the fake rig's rectified pairs equal fx9 preprocess's of the pairs they show" test $same -eq 1
fi

# Two live sources that never end, stopped by SIGINT: exit 0, the report, both files of every
# pair. Free-running (not triggered together), they are out of phase by up to half a frame:
# --sync-us 17000 keeps every pair, and a skew under 16.7 ms shows the two pipelines' PTS compare.
live="gst:videotestsrc is-live=true pattern=checkers-8 ! video/x-raw,width=640,height=480,framerate=30/1"
"$fx9" capture --left "$live" --right "$live" --calib "$tmp/rig.xml" -o "$tmp/live" --sync-us 17000 \
  >"$tmp/out" 2>"$tmp/err" &
pid=$!
for _ in $(seq 1 100); do [ -e "$tmp/live/left_rect_000000.png" ] && break; sleep 0.1; done
kill -INT $pid
wait $pid
check "capture: SIGINT ends a live run with exit 0" test $? -eq 0
check "capture: SIGINT's run prints the report" grep -q "end: stopped by SIGINT" "$tmp/err"
check "capture: SIGINT leaves both files of every pair" \
  bash -c "test \$(ls '$tmp/live' | grep -c '^left_rect') -ge 1 -a \$(ls '$tmp/live' | grep -c '^left_rect') -eq \$(ls '$tmp/live' | grep -c '^right_rect') -a ! -e '$tmp/live/left_rect_000000.png.tmp'"
kept=$(sed -n 's/.*"pairs_kept": \([0-9]*\).*/\1/p' "$tmp/live/sync.json")
skew=$(sed -n 's/.*"max_skew_us": \([-0-9.e+]*\).*/\1/p' "$tmp/live/sync.json")
check "capture: two live pipelines' PTS compare (pairs kept, skew under half a frame)" \
  awk "BEGIN { exit !(${kept:-0} > 0 && ${skew:-1e9} < 16667) }"

# Errors: exit 1, a message naming the source, nothing written.
"$fx9" capture --left "file:$tmp/none.mkv" --right "file:$tmp/right.mkv" --calib "$tmp/rig.xml" -o "$tmp/e1" 2>"$tmp/err"
check "capture: a missing file exits 1 naming it" bash -c "test $? -eq 1 && grep -q 'file:$tmp/none.mkv: no such file' '$tmp/err'"
"$fx9" capture --left v4l2:/dev/video_fx9_absent --right "file:$tmp/right.mkv" --calib "$tmp/rig.xml" 2>"$tmp/err"
check "capture: an absent V4L2 camera exits 1" bash -c "test $? -eq 1 && grep -q 'v4l2:/dev/video_fx9_absent: no such device' '$tmp/err'"
"$fx9" capture --left "file:$tmp/left.mkv" --right "file:$tmp/right.mkv" 2>"$tmp/err"
check "capture: no calibration is an error" bash -c "test $? -eq 1 && grep -q 'give the stereo calibration' '$tmp/err'"
"$fx9" capture --left "file:$tmp/left.mkv" --right camera0 --calib "$tmp/rig.xml" 2>"$tmp/err"
check "capture: a bad source spec is an error" bash -c "test $? -eq 1 && grep -q \"'camera0': not a source\" '$tmp/err'"
"$fx9" capture --left "gst:videotestsrc num-buffers=2 ! video/x-raw,width=64,height=48" \
  --right "gst:videotestsrc num-buffers=2 ! video/x-raw,width=64,height=48" --calib "$tmp/rig.xml" -o "$tmp/e2" 2>"$tmp/err"
check "capture: frames of another size than the calibration's exit 1" \
  bash -c "test $? -eq 1 && grep -q '64x48 frames, the calibration is for 640x480' '$tmp/err'"
check "capture: nothing written on failure" test ! -e "$tmp/e1" -a ! -e "$tmp/e2/left_rect_000000.png"

echo "capture CLI: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
