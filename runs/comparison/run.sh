#!/usr/bin/env bash
# The neuromodulated-vs-monolithic comparison (the study's Figure 13): runs of each from
# the same stage-1 start (runs/stage1), population 30, 40 generations, one per seed.
# Usage: runs/comparison/run.sh SEED...   (this session: seeds 11-16, on two cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
for seed in "$@"; do
  for stage in 2 monolithic; do
    label=$([ "$stage" = 2 ] && echo neuromodulated || echo monolithic)
    out="runs/comparison/${label}_s${seed}"
    resume=""
    [ -f "$out/checkpoint.json" ] && resume="--resume"
    .venv/bin/nmcpg evolve --stage "$stage" --from runs/stage1 --population 30 \
      --generations 40 --seed "$seed" --workers 1 --no-progress --out "$out" $resume
  done
done
