#!/usr/bin/env bash
# Whole-process figures of the compiler commands, as a CI job or an editor meets them: process
# start included (every shared library loaded, relocated and initialised), measured by hyperfine.
#   bench/startup_bench.sh [FX9]        prints the figures; not a pass/fail test
# - fx9 --version and fx9 --help, beside glslangValidator --version (the Khronos compiler alone)
# - fx9 check of one effect whose stages are all in the disk cache (the edit-check loop)
# - fx9 check of the bundled effects with an empty cache (every stage compiled) and cached
# - peak resident memory (/usr/bin/time) of the cached check and of --version
set -euo pipefail
cd "$(dirname "$0")/.."
fx9=${1:-build/tools/fx9}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cache=$tmp/cache
effect=effects/harris.fx
hf=(hyperfine -N --style basic --warmup 5)
command -v hyperfine >/dev/null || { echo "hyperfine is not installed (apt-get install hyperfine)"; exit 2; }

echo "== $fx9 ($(nproc) cores)"
echo "-- start-up: --version and --help, and glslangValidator --version beside them"
beside=()
command -v glslangValidator >/dev/null && beside=("glslangValidator --version")
"${hf[@]}" "$fx9 --version" "$fx9 --help" "${beside[@]}" 2>&1 | grep -E "^Benchmark|Time|Range"

echo "-- fx9 check $effect, every stage in the disk cache"
"$fx9" check --cache-dir "$cache" "$effect" >/dev/null
"${hf[@]}" "$fx9 check --cache-dir $cache $effect" 2>&1 | grep -E "^Benchmark|Time|Range"

echo "-- fx9 check effects/ (the bundled effects), empty cache then cached"
hyperfine --style basic --warmup 1 --runs 5 --prepare "rm -rf $tmp/cold" \
  "$fx9 check --cache-dir $tmp/cold effects" 2>&1 | grep -E "^Benchmark|Time|Range"
"$fx9" check --cache-dir "$cache" effects >/dev/null
"${hf[@]}" "$fx9 check --cache-dir $cache effects" 2>&1 | grep -E "^Benchmark|Time|Range"

echo "-- peak resident memory"
for args in "--version" "check --cache-dir $cache $effect"; do
  # shellcheck disable=SC2086
  /usr/bin/time -o "$tmp/rss" -f "%M" "$fx9" $args >/dev/null 2>&1
  kib=$(tail -1 "$tmp/rss")
  echo "fx9 $args: $((kib / 1024)) MiB ($kib KiB)"
done
