#!/usr/bin/env bash
# Runs every fuzz target of a VOLT_FUZZ build for SECONDS each, two at a time, from a working
# copy of its seed and regression corpora; prints executions, coverage and findings per target.
# Usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]
set -euo pipefail
build=$1 seconds=$2
shift 2
src=$(cd "$(dirname "$0")" && pwd)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=($(ls "$build/bin" | sed -n 's/^fuzz_//p'))
mkdir -p "$build/findings" "$build/fuzz-logs"

# The targets that read PNGs through OpenImageIO, whose reader longjmps past a string on a broken
# stream (its leak is suppressed by name, tests/lsan-suppressions.txt): their allocations are
# unwound in full, since the fast unwinder stops at libstdc++'s frames, short of the name.
slow_unwind=" image texture gltf "

run() {
  local t=$1 work="$build/fuzz-corpus/$1" unwind=1
  mkdir -p "$work"
  cp -n "$src/corpus/$t"/* "$work"/ 2>/dev/null || true
  cp -n "$src/regressions/$t"/* "$work"/ 2>/dev/null || true
  [[ $slow_unwind == *" $t "* ]] && unwind=0
  # 60 s an input before a timeout or a slow unit: regressions/csg/exponential-recursion.csg
  # runs to the language's step limit in 1.6 s in a release build, in 24 s under the sanitizers.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:fast_unwind_on_malloc=$unwind UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$src/../tests/lsan-suppressions.txt" \
    "$build/bin/fuzz_$t" "$work" -max_total_time="$seconds" -timeout=60 -report_slow_units=60 -rss_limit_mb=3072 \
    -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/findings/$t-" \
    > "$build/fuzz-logs/$t.log" 2>&1 || true
  local execs cov found
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-logs/$t.log" | tail -1 || true)
  cov=$( (grep -o 'cov: [0-9]*' "$build/fuzz-logs/$t.log" || true) | tail -1 | cut -d' ' -f2)
  found=$(ls "$build/findings" | grep -c "^$t-" || true)
  printf '%-10s %10s executions  %6s edges  %3s findings\n' "$t" "${execs:-?}" "${cov:-?}" "$found"
}

for ((i = 0; i < ${#targets[@]}; i += 2)); do
  run "${targets[i]}" &
  [ $((i + 1)) -lt ${#targets[@]} ] && run "${targets[i + 1]}" &
  wait
done
