#!/usr/bin/env bash
# Times two builds of VolVis against each other, alternating them so that the machine's drift falls on both:
# each round runs A's `bench` and then B's with the same arguments, and prints each one's median and the
# process's CPU time per timed frame (ms). Quote the rounds side by side, not one figure alone.
#
# Build each jar first (mvn -q -B package -DskipTests, then copy target/volvis.jar to another name, before and after
# the change). The jars run with the project's target/lib on the class path, so they may be kept anywhere.
# Run from anywhere:
#   tools/alternate_bench.sh A.jar B.jar ROUNDS BENCH-ARGS...
# for instance, from the project's root,
#   tools/alternate_bench.sh target/before.jar target/after.jar 3 ../shared/datasets/fld/mni-t1.fld \
#       --tf ../shared/bench/tf-mni-brain.json --size 512 --frames 36 --warmup 12 --step 0.5 --shading --threads 1
set -euo pipefail
if [ $# -lt 4 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
a=$1; b=$2; rounds=$3; shift 3
lib="$(cd "$(dirname "$0")/.." && pwd)/target/lib"
[ -d "$lib" ] || { echo "no $lib: build the project first (mvn -q -B package -DskipTests)" >&2; exit 2; }
for r in $(seq 1 "$rounds"); do
  line="round $r:"
  for jar in "$a" "$b"; do
    out=$(java -cp "$jar:$lib/*" volvis.app.Main bench "$@")
    median=$(sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' <<<"$out" | tail -1)
    cpu=$(sed -n 's/.*cpu_ms_per_frame=\([0-9.]*\).*/\1/p' <<<"$out" | tail -1)
    line="$line  $(basename "$jar") $median / $cpu"
  done
  echo "$line"
done
