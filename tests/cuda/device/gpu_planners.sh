#!/usr/bin/env bash
# One call on the GPU machine: the planners' benchmarks (batches of thousands of queries) on the CPU's cores and on
# the CUDA backend, back to back; run after gpu_run.sh has checked the kernels. Output: $OUT/planners.log.
set -u
here="$(cd "$(dirname "$0")/../../.." && pwd)/.device"
sd=/tmp/settle-device
mkdir -p "$sd" && tar -xJf "$here/pack.tar.xz" -C "$sd"
export LD_LIBRARY_PATH="$sd/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
log="$OUT/planners.log"
{
  nvidia-smi --query-gpu=name --format=csv,noheader
  echo "nproc $(nproc)"
  for b in cpu cuda; do
    echo "== bench place --backend $b"
    timeout 100 "$sd/bin/settle" bench place --data "$sd/data" --bullet-positions 0 --backend $b 2>&1 | grep -E "planner|nodes"
  done
  for b in cpu cuda; do
    echo "== bench grasp --backend $b"
    timeout 150 "$sd/bin/settle" bench grasp --repeats 1 --data "$sd/data" --hand assets/grippers/hands/schunk_sdh.hand.json --backend $b 2>&1 | grep -E "planner|rotations|closing"
  done
} >"$log" 2>&1
cat "$log"
