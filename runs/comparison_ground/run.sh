#!/usr/bin/env bash
# The neuromodulated-vs-monolithic comparison on the chosen numerics (configs/
# comparison_ground.yaml): one run per stage and seed, each on one worker, resumed where a
# checkpoint exists. Usage: runs/comparison_ground/run.sh STAGE SEED...
#   (STAGE 2 or monolithic; this session: seeds 11-16 of each, two chains on two cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
stage="$1"; shift
label=$([ "$stage" = 2 ] && echo neuromodulated || echo monolithic)
for seed in "$@"; do
  out="runs/comparison_ground/${label}_s${seed}"
  resume=""
  [ -f "$out/checkpoint.json" ] && resume="--resume"
  .venv/bin/nmcpg evolve --config configs/comparison_ground.yaml --stage "$stage" \
    --seed "$seed" --from runs/stage1_robust --workers 1 --no-progress --out "$out" $resume
done
