#!/usr/bin/env bash
# One call on the GPU machine: unpack pack.tar.xz, run the gpu tests, `settle bench base --backend cuda --json`, and
# one placement on each backend; logs and results go to $OUT.
set -u
here="$(cd "$(dirname "$0")/../../.." && pwd)/.device"
export sd=/tmp/settle-device
mkdir -p "$sd" && tar -xJf "$here/pack.tar.xz" -C "$sd"
# prepend: the driver's libcuda may be found through the LD_LIBRARY_PATH already set
export LD_LIBRARY_PATH="$sd/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" SETTLE_DATA_DIR="$sd/data"
log="$OUT/run.log"
# built on Debian 12 (glibc 2.36): where the machine's glibc is older, start through the glibc we carried
run() { "$@"; }
if ! "$sd/bin/settle" --version >/dev/null 2>&1; then
  echo "settle does not start with this machine's glibc; using the carried one" >>"$log"
  run() { "$sd/glibc/ld-linux-x86-64.so.2" --library-path "$sd/glibc:$LD_LIBRARY_PATH" "$@"; }
fi
{
  nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.sm,clocks.max.sm --format=csv
  echo "nproc $(nproc); $(uptime)"
  ldd "$sd/bin/settle" "$sd/bin/cuda_backend_test" | grep "not found"
  run "$sd/bin/settle" --version
  run "$sd/bin/settle" query contacts --backend cuda --moving "$sd/data/objects/ycb/Banana.obj" \
    --fixed "$sd/data/areas/countertop.stl" | head -5
} >"$log" 2>&1
s=$SECONDS
timeout 120 bash -c "$(declare -f run); run $sd/bin/cuda_backend_test" >"$OUT/cuda_backend_test.log" 2>&1
echo "cuda_backend_test rc $? in $((SECONDS - s)) s" >>"$log"
s=$SECONDS
timeout 150 bash -c "$(declare -f run); run $sd/bin/settle bench base --backend cuda --repeats 3 --brute-queries 2 --data $sd/data --json" >"$OUT/bench_base.json" 2>"$OUT/bench_base.err"
echo "bench base rc $? in $((SECONDS - s)) s" >>"$log"
for b in cpu cuda; do
  s=$SECONDS
  timeout 25 bash -c "$(declare -f run); run $sd/bin/settle place --object $sd/data/objects/ycb/MustardBottle.obj \
    --area $sd/data/areas/busbin.stl --area-triangles 1000 --spacing 0.01 --backend $b --out $OUT/place_$b.json" >>"$OUT/place.log" 2>&1
  echo "place --backend $b rc $? in $((SECONDS - s)) s" >>"$log"
done
grep -E "^\[|cuda\]|Failure|error|differs|Expected|Which|actual" "$OUT/cuda_backend_test.log" | head -60
cat "$log"
python3 - "$OUT/bench_base.json" <<'PY'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
except Exception as e:
    print("bench json unreadable:", e); sys.exit()
print(r["machine"])
for w in r["workloads"]:
    for k in ("translate", "rotate"):
        j = w[k]
        c = j.get("cuda", {})
        print(w["name"], k, "kd1 %.0f" % j["kd_1_thread"]["qps"], "kd%d %.0f" % (j["kd_all_cores"]["threads"], j["kd_all_cores"]["qps"]),
              "cuda %.0f (%.2fx)" % (c.get("qps", 0), c.get("vs_kd_all_cores", 0)),
              "cuda1 %.0f" % c.get("one_thread_per_query", {}).get("qps", 0),
              "err", j["precision"].get("cuda_vs_kd"), j["precision"].get("cuda_one_thread_vs_kd"))
PY
python3 - "$OUT/place_cpu.json" "$OUT/place_cuda.json" <<'PY'
import json, sys
try:
    a, b = (json.load(open(f)) for f in sys.argv[1:3])
except Exception as e:
    print("place results unreadable:", e); sys.exit()
pa, pb = a["placements"], b["placements"]
flat = lambda m: [v for row in m for v in row]
diff = max((max(abs(x - y) for x, y in zip(flat(p["pose"]), flat(q["pose"]))) for p, q in zip(pa, pb)), default=0)
print("place: cpu %d placements, cuda %d, largest pose difference %.3g" % (len(pa), len(pb), diff))
PY
