#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (parser libraries only) and fuzzes each for a bounded time.
#   scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET_NAME...]
#   scripts/fuzz.sh --runs N [TARGET_NAME...]   N inputs per target from seed 1: deterministic (CI)
# New findings are written to build/fuzz/findings/<name>/; copy the ones that crashed into
# fuzz/corpus/<name>/ once fixed, so ctest replays them from then on.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
limit=(-max_total_time="${1:-60}")
fresh=0
if [[ "${1:-}" == "--runs" ]]; then limit=(-runs="$2" -seed=1); fresh=1; shift 2; else shift || true; fi
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang (apt-get install clang)" >&2; exit 1; }
dir="$here/build/fuzz"
cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCAVERN_FUZZ=ON -DCAVERN_SANITIZE=ON -DCAVERN_BUILD_BENCH=OFF >/dev/null
names=("$@")
if ((${#names[@]} == 0)); then
  for f in "$here"/fuzz/*_fuzz.cpp; do b=$(basename "$f" _fuzz.cpp); names+=("$b"); done
fi
targets=(); for n in "${names[@]}"; do targets+=("fuzz_$n"); done
cmake --build "$dir" -j "$(nproc)" --target "${targets[@]}"
for n in "${names[@]}"; do
  # --runs starts from the shipped corpus alone each time (what was found before would change the run).
  ((fresh)) && rm -rf "$dir/work/$n"
  mkdir -p "$dir/findings/$n" "$dir/work/$n"
  echo "==> fuzz_$n (${limit[*]})"
  "$dir/fuzz/fuzz_$n" "${limit[@]}" -artifact_prefix="$dir/findings/$n/" \
    "$dir/work/$n" "$here/fuzz/corpus/$n" 2>&1 | tail -3
done
