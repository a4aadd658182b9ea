#!/usr/bin/env bash
# Runs issue 5's benchmarks, the one documented command: cavern against Mesa llvmpipe (as is and
# with tuned malloc), the full-CAVE replay (p50/p99), and callgrind instruction counts per frame.
#
#   scripts/bench.sh [--quick] [--threads N] [--out DIR] [--no-build] [--build-dir DIR]
#
#   --quick      a smoke run (5 timed frames per comparison scene, 90 replay frames, 1 callgrind frame)
#   --threads N  cavern's threads and LP_NUM_THREADS (default 2)
#   --out DIR    where the results go (default docs/bench/llvmpipe)
#   --no-build   use the existing build/release binaries
#   --build-dir DIR  configure and build (Release, the two programs only) in DIR instead of
#                build/release (e.g. a session's own build folder)
#
# Steps:
#   1. builds Release (scripts/build.sh release; only the programs it runs)
#   2. build/release/bench/llvmpipe/llvmpipe_compare twice: as is, and with GLIBC_TUNABLES set so
#      that glibc's malloc keeps llvmpipe's per-frame buffers mapped (it faults them back in every
#      frame otherwise); compare.csv: cavern as is against the faster llvmpipe run
#   3. cavern replay of 2CylinderEngine.glb on cave4.json, 900 frames, no images: summary.json's p50/p99
#   4. valgrind --tool=callgrind on a short replay (--threads 0), collecting only inside
#      FrameRenderer::render: instructions per frame and the top functions
# Writes compare_default_malloc.csv, compare_tuned_malloc.csv, compare.csv, cave_replay_summary.json,
# callgrind_top.txt and summary.txt to the output folder.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
quick=0
threads=2
out="$here/docs/bench/llvmpipe"
build=1
build_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --threads) threads=${2:?--threads needs a value}; shift ;;
    --out) out=${2:?--out needs a value}; shift ;;
    --no-build) build=0 ;;
    --build-dir) build_dir=${2:?--build-dir needs a value}; shift ;;
    -h|--help) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

model=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
tunables="glibc.malloc.mmap_threshold=2147483647:glibc.malloc.trim_threshold=4294967295:glibc.malloc.top_pad=268435456"
bin=$(cd "$here" && realpath -m "${build_dir:-build/release}")
if [ "$quick" = 1 ]; then compare_opts=(--quick); replay_frames=90; callgrind_frames=1
else compare_opts=(); replay_frames=900; callgrind_frames=3; fi
mkdir -p "$out"
work=$(mktemp -d "${TMPDIR:-/tmp}/cavern_bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
start=$(date +%s)

echo "== 1. build (Release)"
if [ "$build" = 1 ] && [ -n "$build_dir" ]; then
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j "$(nproc 2>/dev/null || echo 2)" --target cavern llvmpipe_compare valgrind_hwy_shim
elif [ "$build" = 1 ]; then
  CAVERN_BUILD_TARGETS="${CAVERN_BUILD_TARGETS:-cavern llvmpipe_compare valgrind_hwy_shim}" "$here/scripts/build.sh" release
fi
for f in "$bin/cli/cavern" "$bin/bench/llvmpipe/llvmpipe_compare"; do
  [ -x "$f" ] || { echo "bench.sh: $f is missing (EGL/OpenGL dev files? scripts/install-deps.sh)" >&2; exit 1; }
done
[ -f "$model" ] || { echo "bench.sh: $model is missing (assimp-utils / libassimp test models)" >&2; exit 1; }
for tool in valgrind callgrind_annotate; do
  command -v "$tool" >/dev/null || { echo "bench.sh: $tool is missing (scripts/install-deps.sh installs valgrind)" >&2; exit 1; }
done

echo "== 2. cavern against llvmpipe ($threads threads)"
echo "-- 2a. glibc malloc as is"
"$bin/bench/llvmpipe/llvmpipe_compare" --threads "$threads" "${compare_opts[@]}" --csv "$out/compare_default_malloc.csv"
echo "-- 2b. GLIBC_TUNABLES=$tunables"
GLIBC_TUNABLES="$tunables" "$bin/bench/llvmpipe/llvmpipe_compare" --threads "$threads" "${compare_opts[@]}" \
  --csv "$out/compare_tuned_malloc.csv"

# compare.csv: cavern as is (2a, glibc's default malloc) against the faster llvmpipe run (by
# median) of 2a and 2b, per scene; cavern under the tuned malloc (2b) is listed beside it.
awk -F, -v OFS=, '
  FNR == 1 { for (i = 1; i <= NF; ++i) col[FILENAME, $i] = i; next }
  function get(f, name) { return $(col[f, name]) }
  FILENAME == ARGV[1] {
    s = $1; order[++n] = s
    views[s] = get(ARGV[1], "views"); px[s] = get(ARGV[1], "pixels_per_frame"); tri[s] = get(ARGV[1], "triangles_per_frame")
    cmed[s] = get(ARGV[1], "cavern_ms_median"); cbest[s] = get(ARGV[1], "cavern_ms_best"); ccpu[s] = get(ARGV[1], "cavern_cpu_ms_median")
    dmed[s] = get(ARGV[1], "llvmpipe_ms_median"); dbest[s] = get(ARGV[1], "llvmpipe_ms_best"); dcpu[s] = get(ARGV[1], "llvmpipe_cpu_ms_median")
    cov[s] = get(ARGV[1], "coverage_agree"); dep[s] = get(ARGV[1], "depth_agree"); thr = get(ARGV[1], "threads")
    next
  }
  {
    s = $1; tmed[s] = get(ARGV[2], "llvmpipe_ms_median"); tbest[s] = get(ARGV[2], "llvmpipe_ms_best"); tcpu[s] = get(ARGV[2], "llvmpipe_cpu_ms_median")
    ctmed[s] = get(ARGV[2], "cavern_ms_median"); ctbest[s] = get(ARGV[2], "cavern_ms_best")
  }
  END {
    print "scene,views,pixels_per_frame,triangles_per_frame,threads,cavern_ms_median,cavern_ms_best," \
          "llvmpipe_default_ms_median,llvmpipe_default_ms_best,llvmpipe_tuned_ms_median,llvmpipe_tuned_ms_best," \
          "llvmpipe_faster_malloc,llvmpipe_ms_median,llvmpipe_ms_best,cavern_mtri_s,cavern_mpix_s,llvmpipe_mtri_s," \
          "llvmpipe_mpix_s,ratio_llvmpipe_over_cavern,coverage_agree,depth_agree,goal_3x_at_99.5pct," \
          "cavern_cpu_ms_median,llvmpipe_cpu_ms_median,cpu_ratio_llvmpipe_over_cavern,ratio_best_llvmpipe_over_cavern," \
          "cavern_tuned_ms_median,cavern_tuned_ms_best"
    for (k = 1; k <= n; ++k) {
      s = order[k]
      best = "default"; lmed = dmed[s]; lcpu = dcpu[s]
      if ((s in tmed) && tmed[s] != "" && (lmed == "" || tmed[s] + 0 < lmed + 0)) { best = "tuned"; lmed = tmed[s]; lcpu = tcpu[s] }
      lbest = dbest[s]
      if (lbest == "" || ((s in tbest) && tbest[s] != "" && tbest[s] + 0 < lbest + 0)) lbest = tbest[s]
      ratio = (cmed[s] > 0 && lmed != "") ? sprintf("%.3f", lmed / cmed[s]) : ""
      ratiobest = (cbest[s] > 0 && lbest != "") ? sprintf("%.3f", lbest / cbest[s]) : ""
      cpuratio = (ccpu[s] > 0 && lcpu != "") ? sprintf("%.3f", lcpu / ccpu[s]) : ""
      goal = (ratio != "" && ratio + 0 >= 3 && dep[s] + 0 >= 0.995) ? "yes" : "no"
      cmt = cmed[s] > 0 ? tri[s] / (cmed[s] * 1e3) : 0; cmp = cmed[s] > 0 ? px[s] / (cmed[s] * 1e3) : 0
      lmt = lmed > 0 ? tri[s] / (lmed * 1e3) : 0; lmp = lmed > 0 ? px[s] / (lmed * 1e3) : 0
      printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%.3f,%.3f,%.3f,%.3f,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", s, views[s], px[s], tri[s],
             thr, cmed[s], cbest[s], dmed[s], dbest[s], tmed[s], tbest[s], best, lmed, lbest, cmt, cmp, lmt, lmp, ratio, cov[s], dep[s],
             goal, ccpu[s], lcpu, cpuratio, ratiobest, ctmed[s], ctbest[s]
    }
  }' "$out/compare_default_malloc.csv" "$out/compare_tuned_malloc.csv" > "$out/compare.csv"

comparison_table() {
  awk -F, 'NR == 1 { next }
    { if (!h++) printf "%-11s %10s | %15s | %15s %7s | %15s | %6s %6s | %6s %6s %5s | %8s %8s | %s\n", "scene", "tris/frame",
                        "cavern med/best", "llvmpipe m/b", "malloc", "lp default m/b", "lp/cav", "(best)", "cavcpu", "lp cpu", "ratio",
                        "coverage", "cov+dep", "goal"
      printf "%-11s %10s | %7.1f/%7.1f | %7.1f/%7.1f %7s | %7.1f/%7.1f | %6.2f %6.2f | %6.1f %6.1f %5.2f | %7.3f%% %7.3f%% | %s\n",
             $1, $4, $6, $7, $13, $14, $12, $8, $9, $19, $26, $23, $24, $25, 100 * $20, 100 * $21, $22 }' "$out/compare.csv"
  echo "(ms per frame, median/best of the timed frames; lp/cav: llvmpipe (faster malloc) median / cavern (as is) median, (best): the"
  echo " same for the best frames; cpu: process CPU ms per frame; goal: lp/cav >= 3 at >= 99.5 % coverage+depth agreement)"
}
echo
echo "-- cavern (as is) against the faster llvmpipe run"
comparison_table

echo
echo "== 3. full CAVE: cavern replay, cave4.json stereo, 2CylinderEngine.glb, $replay_frames frames, $threads threads"
"$bin/cli/cavern" replay --scene "$model" --frames "$replay_frames" --threads "$threads" --images none \
  --out "$work/replay" --quiet
cp "$work/replay/summary.json" "$out/cave_replay_summary.json"
json_number() { sed -n "s/.*\"$1\": \([0-9.eE+-]*\).*/\1/p" "$2" | head -1; }
p50=$(printf '%.2f' "$(json_number p50 "$work/replay/summary.json")")
p99=$(printf '%.2f' "$(json_number p99 "$work/replay/summary.json")")
echo "replay frame time: p50 $p50 ms, p99 $p99 ms (goal: p99 <= 11.1 ms, 90 Hz)"

echo
echo "== 4. callgrind: $callgrind_frames replay frame(s), --threads 0, counted inside FrameRenderer::render only"
# libhwy (via OpenImageIO and libjxl) executes RDTSCP when it loads, which valgrind 3.19 cannot
# decode on this CPU: preload bench/llvmpipe/ValgrindHwyShim.cpp, which replaces that one call.
preload=""
if ldd "$bin/cli/cavern" 2>/dev/null | grep libhwy >/dev/null; then  # not grep -q: pipefail
  preload="$bin/bench/llvmpipe/libvalgrind_hwy_shim.so"
  [ -f "$preload" ] || { echo "bench.sh: $preload is missing (build target valgrind_hwy_shim)" >&2; exit 1; }
fi
LD_PRELOAD="$preload${LD_PRELOAD:+:$LD_PRELOAD}" valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" --toggle-collect='cavern::FrameRenderer::render(*' \
  "$bin/cli/cavern" replay --scene "$model" --frames "$callgrind_frames" --threads 0 --images none \
  --out "$work/callgrind_replay" --quiet > "$work/callgrind.log" 2>&1 || { cat "$work/callgrind.log" >&2; exit 1; }
total_ir=$(sed -n 's/^\(summary\|totals\): *\([0-9]*\).*/\2/p' "$work/callgrind.out" | head -1)
ir_per_frame=$(awk -v t="$total_ir" -v f="$callgrind_frames" 'BEGIN { printf "%.0f", t / f }')
echo "instructions per frame: $ir_per_frame ($total_ir over $callgrind_frames frame(s))"
top_functions() {  # $1: yes (inclusive) or no (self): the function table of callgrind_annotate
  callgrind_annotate --auto=no --inclusive="$1" "$work/callgrind.out" 2>/dev/null |
    awk '/file:function/ { table = 1; getline; next } table && NF' | head -"$2" || true
}
{
  echo "callgrind, $callgrind_frames replay frame(s) of 2CylinderEngine.glb on cave4.json, --threads 0, collected inside"
  echo "FrameRenderer::render only: $total_ir instructions, $ir_per_frame per frame"
  echo
  echo "self (exclusive) instructions, top 20:"
  top_functions no 20
  echo
  echo "inclusive instructions, top 30:"
  top_functions yes 30
} > "$out/callgrind_top.txt"
echo "top functions (self instructions):"
top_functions no 15 | cut -c1-160

elapsed=$(( $(date +%s) - start ))
{
  echo "scripts/bench.sh$( [ "$quick" = 1 ] && echo ' --quick') on $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$here" diff --quiet HEAD -- engine 2>/dev/null || echo ' + uncommitted engine changes')"
  echo "machine: $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/^Mem:/ {print $2}') GiB;" \
       "GL: $(awk -F, 'NR == 2 { print $10 }' "$out/compare_default_malloc.csv"); threads $threads"
  echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "cavern (as is) against the faster llvmpipe run:"
  comparison_table
  echo
  echo "full CAVE replay ($replay_frames frames, 8 views): p50 $p50 ms, p99 $p99 ms (goal p99 <= 11.1 ms)"
  echo "callgrind ($callgrind_frames frame(s), --threads 0): $ir_per_frame instructions per frame; top functions (self):"
  top_functions no 12 | cut -c1-200
  echo "took ${elapsed} s"
} > "$out/summary.txt"
echo
echo "wrote $out/{compare_default_malloc,compare_tuned_malloc,compare}.csv, cave_replay_summary.json, callgrind_top.txt, summary.txt (${elapsed} s)"
