#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each for N seconds (default 30).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
build_dir="$root/build-fuzz"
# -O1 with line tables, as libFuzzer's documentation builds its targets.
CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRATA_FUZZ=ON \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  -DSTRATA_WITH_TESTS=OFF -DSTRATA_WITH_BENCHMARKS=OFF -DSTRATA_WITH_PHYSICS=OFF \
  > "$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
# Only the fuzz targets: each compiles its own instrumented copy of what it fuzzes.
targets=$(ninja -C "$build_dir" -t targets all | sed -n 's/^\(fuzz_[a-z0-9_]*\): phony$/\1/p' | sort -u)
[ -n "$targets" ] || { echo "FAIL: no fuzz targets were configured"; exit 1; }
ninja -C "$build_dir" $targets
status=0
for target in "$build_dir"/tests/fuzz/fuzz_*; do
  [ -x "$target" ] || continue
  name=$(basename "$target")
  work="$build_dir/fuzz_corpus/$name"
  mkdir -p "$work"
  # Seeds: the checked-in ones, the shipped files of the target's kind, and for model files a
  # tiny model the target trains and saves with the real code, for DDS payloads well-formed
  # samples of each topic type (STRATA_FUZZ_SEED_DIR).
  seed_dirs=()
  [ -d "$root/tests/fuzz/seeds/${name#fuzz_}" ] && seed_dirs+=("$root/tests/fuzz/seeds/${name#fuzz_}")
  case "$name" in
    fuzz_world_config) seed_dirs+=("$root/worlds") ;;
    fuzz_urdf) seed_dirs+=("$root/robots/turtlebot") ;;
  esac
  seed_env=()
  if [[ "$name" == fuzz_model_* || "$name" == fuzz_dds_payload ]]; then
    mkdir -p "$build_dir/fuzz_seeds/$name"
    seed_env=(env "STRATA_FUZZ_SEED_DIR=$build_dir/fuzz_seeds/$name")
    seed_dirs+=("$build_dir/fuzz_seeds/$name")
  fi
  echo "== $name for ${seconds}s"
  if ! "${seed_env[@]}" "$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 "$work" "${seed_dirs[@]}" > "$build_dir/$name.log" 2>&1; then
    tail -50 "$build_dir/$name.log"
    echo "FAIL: $name found a crash (log: $build_dir/$name.log)"
    status=1
  else
    grep -E "stat::number_of_executed_units|Done" "$build_dir/$name.log" | tail -2
  fi
done
exit $status
