#!/usr/bin/env bash
# One run of record against VTK's CPU ray caster (docs/PERFORMANCE.md): each case renders with VTK's
# vtkFixedPointVolumeRayCastMapper and then with VolVis, one right after the other, 512 x 512, step
# 0.5, 12 frames turning about the volume, and prints both medians and their ratio (ours / VTK).
#
# Set-up, once, from the project's root (VTK in a venv beside the project, the jar, the 256^3 phantom):
#   python3 -m venv ../vtkvenv && ../vtkvenv/bin/pip install -q vtk numpy
#   mvn -q -B package -DskipTests && mvn -q -B test-compile
#   java -cp "target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :)" volvis.bench.ScalingBench --write 256 /tmp/shepp-256.fld
# The window's own default transfer functions (the data's default, far more translucent than the presets)
# are written as presets for both renderers at each run, into target/.
# Run:
#   tools/vtk_side_by_side.sh [ROUNDS]
# WARMUP=N gives VolVis N untimed frames before its 12 (default 1, the anchor's own protocol: VTK renders one
# untimed frame). More let the JIT finish compiling the ray loops first, as the window's start-up warm-up does,
# so the median is the steady state a user sees while turning the view.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-1}
warmup=${WARMUP:-1}
py=../vtkvenv/bin/python
vtk=../shared/bench/vtk_fixedpoint.py
d=../shared/datasets/fld
brain=../shared/bench/tf-mni-brain.json
ct=src/main/resources/volvis/presets/ct-stent.json
phantom=${PHANTOM:-/tmp/shepp-256.fld}
classpath="target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :)"
java -cp "$classpath" volvis.bench.DefaultPreset $d/mni-t1.fld target/default-mni-t1.json >/dev/null
java -cp "$classpath" volvis.bench.DefaultPreset $d/mri-head.fld target/default-mri-head.json >/dev/null

# name | file | preset | mode (composite = with shading, mip)
cases=(
  "mni-t1 composite|$d/mni-t1.fld|$brain|composite"
  "stent-ct composite|$d/stent-ct.fld|$ct|composite"
  "phantom-256 composite|$phantom|$ct|composite"
  "headsq-ct composite|$d/headsq-ct.fld|$ct|composite"
  "mri-head composite|$d/mri-head.fld|$brain|composite"
  "mni-t1 window default|$d/mni-t1.fld|target/default-mni-t1.json|composite"
  "mri-head window default|$d/mri-head.fld|target/default-mri-head.json|composite"
  "mni-t1 mip|$d/mni-t1.fld|$brain|mip"
  "stent-ct mip|$d/stent-ct.fld|$ct|mip"
)

median() { sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p' | tail -1; }

declare -A ours
for r in $(seq 1 "$rounds"); do
  echo "round $r"
  for c in "${cases[@]}"; do
    IFS='|' read -r name file tf mode <<<"$c"
    [ -f "$file" ] || { echo "  $name: $file missing, skipped"; continue; }
    if [ "$mode" = mip ]; then
      v=$($py $vtk "$file" --tf "$tf" --size 512 --frames 12 --step 0.5 --mode mip | median)
      o=$(java -jar target/volvis.jar bench "$file" --tf "$tf" --size 512 --frames 12 --warmup "$warmup" --step 0.5 --mode mip | median)
    else
      v=$($py $vtk "$file" --tf "$tf" --size 512 --frames 12 --step 0.5 | median)
      o=$(java -jar target/volvis.jar bench "$file" --tf "$tf" --size 512 --frames 12 --warmup "$warmup" --step 0.5 --shading | median)
    fi
    ours[$name]=$o
    awk -v n="$name" -v o="$o" -v v="$v" 'BEGIN { printf "  %-24s ours %7.1f ms  VTK %7.1f ms  ratio %.2f\n", n, o, v, o / v }'
  done
  i=$(java -jar target/volvis.jar bench $d/mni-t1.fld --tf $brain --size 512 --frames 12 --warmup "$warmup" --step 0.5 --shading --interactive | median)
  t=$(java -jar target/volvis.jar bench $d/mni-t1.fld --mode tf2d --size 512 --frames 12 --warmup "$warmup" --step 0.5 --shading | median)
  ti=$(java -jar target/volvis.jar bench $d/mni-t1.fld --mode tf2d --size 512 --frames 12 --warmup "$warmup" --step 0.5 --shading --interactive | median)
  m=$(java -jar target/volvis.jar bench $d/mni-t1.fld --tf $brain --size 512 --frames 12 --warmup "$warmup" --step 0.5 --shading | median)
  md=${ours["mni-t1 window default"]:-?}
  echo "  mni-t1 interactive (k = 3, shaded): $i ms, tf2d $ti ms; full: composite+shading $m ms (the window's 1D default $md ms), tf2d+shading $t ms"
done
