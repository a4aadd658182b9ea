#!/usr/bin/env bash
# Cluster figures (issue 8): the per-frame synchronisation cost against ranks and payload, the
# shipped CAVE's frame time against ranks on this machine, and what they predict for N real nodes.
#   scripts/bench-cluster.sh [--quick]      writes docs/bench/cluster/{sync.csv,replay.csv,summary.txt}
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
quick=0; [[ "${1:-}" == "--quick" ]] && quick=1
out="$here/docs/bench/cluster"
mkdir -p "$out"
bash "$here/scripts/install-deps.sh" >/dev/null
CAVERN_BUILD_TARGETS="cavern sync_bench" bash "$here/scripts/build.sh" release >/dev/null
mpirun=(mpirun --allow-run-as-root --oversubscribe --mca btl self,vader --bind-to none)
bench="$here/build/release/bench/cluster/sync_bench"
cavern="$here/build/release/cli/cavern"
engine=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
frames=$((quick ? 60 : 360)); syncFrames=$((quick ? 100 : 1000))
{
  echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "commit: $(git -C "$here" rev-parse --short HEAD)"
  echo
  echo "== per-frame synchronisation (frame state + payload broadcast, swap barrier), shared memory on one host"
} | tee "$out/summary.txt"
rm -f "$out/sync.csv"
for np in 1 2 3 4; do
  "${mpirun[@]}" -np "$np" "$bench" --frames "$syncFrames" --csv "$out/sync.csv" | tee -a "$out/summary.txt"
done
echo | tee -a "$out/summary.txt"
echo "== cave4 stereo (8 views), 2CylinderEngine, $frames frames: frame time against ranks (2 cores shared)" | tee -a "$out/summary.txt"
echo "ranks,threads_per_rank,frame_ms_p50,frame_ms_p99,max_rank_render_ms_p50,max_barrier_wait_ms_p50,sync_ms_p50" > "$out/replay.csv"
for np in 1 2 4; do
  threads=$(( np >= 2 ? 1 : 2 ))
  dir=$(mktemp -d)
  "${mpirun[@]}" -np "$np" "$cavern" replay --cluster --scene "$engine" --frames "$frames" --images none \
    --threads "$threads" --quiet --out "$dir" >/dev/null 2>&1
  python3 - "$dir/summary.json" "$np" "$threads" >> "$out/replay.csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); r = s["cluster"]["per_rank"]
print(f'{sys.argv[2]},{sys.argv[3]},{s["frame_ms"]["p50"]:.2f},{s["frame_ms"]["p99"]:.2f},'
      f'{max(x["render_ms_p50"] for x in r):.2f},{max(x["barrier_wait_ms_p50"] for x in r):.3f},{max(x["sync_ms_p50"] for x in r):.3f}')
PY
  rm -rf "$dir"
done
column -s, -t < "$out/replay.csv" | tee -a "$out/summary.txt"
python3 - "$out/sync.csv" "$out/replay.csv" <<'PY' | tee -a "$out/summary.txt"
import csv, math, sys
# A model for N real nodes on 10 GbE (one rank per node): a broadcast of m bytes costs
# ceil(log2 N) (alpha + m / B) (binomial tree) and the barrier 2 ceil(log2 N) alpha (dissemination),
# with alpha = 25 us (MPI over TCP on 10 GbE, typical small-message latency) and B = 1.1 GB/s.
alpha, B = 25e-6, 1.1e9
state = 160  # bytes: ClusterFrameState
print("\n== predicted per-frame sync cost on 10 GbE (alpha 25 us, 1.1 GB/s; one rank per node)")
print(f'{"nodes":>6} {"state only us":>14} {"+64 KiB edits us":>17} {"share of 11.1 ms":>17}')
for n in (2, 4, 8, 16):
    h = math.ceil(math.log2(n))
    t0 = h * (alpha + state / B) + 2 * h * alpha
    t1 = t0 + h * 65536 / B
    print(f'{n:>6} {t0*1e6:>14.0f} {t1*1e6:>17.0f} {100*t0/11.1e-3:>16.1f}%')
rows = list(csv.DictReader(open(sys.argv[2])))
one = next(r for r in rows if r["ranks"] == "1")
print(f'\none node renders the 8 views in {float(one["frame_ms_p50"]):.1f} ms (p50) on 2 cores; with the views spread '
      'over N such nodes the frame is about 8/N views of render plus the sync above: '
      + ', '.join(f'N={n}: {float(one["frame_ms_p50"]) * math.ceil(8 / n) / 8 + (math.ceil(math.log2(n)) * 3 * alpha) * 1e3:.1f} ms'
                  for n in (2, 4, 8)))
PY
echo "wrote $out/sync.csv, replay.csv, summary.txt"
