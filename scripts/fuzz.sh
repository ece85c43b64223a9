#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang-14, ASan+UBSan) into build-fuzz/ and runs
# each for SECONDS (default 60) with a 2 s timeout per input, on the seed corpora (tests/fuzz/
# seeds, the shipped assets, generated C3D files) and the format's dictionary. A crash, leak
# or hang stops with status 1 and leaves the input in build-fuzz/artifacts/<target>/.
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 15, scripts/fuzz.sh 1200 c3d
# ISOEMP_FUZZ_TIMEOUT=S changes the per-input timeout (wall clock: raise it on a loaded
# machine or at nice 19); ISOEMP_FUZZ_NICE="nice -n 19" runs the targets niced;
# ISOEMP_FUZZ_NO_BUILD=1 runs what is built; ISOEMP_FUZZ_RUNS=N also stops a target after N
# executions (the campaign before a release: ISOEMP_FUZZ_RUNS=1000000 scripts/fuzz.sh 1200).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(c3d trc bvh csv scene urdf mesh batch joints)
build="${ISOEMP_FUZZ_BUILD:-build-fuzz}"
jobs="${ISOEMP_FUZZ_JOBS:-$(nproc)}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  # -O1 with assertions on: an invariant that fails is a finding too.
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_FUZZ="-O1 -gline-tables-only" \
    -DISOEMP_FUZZ=ON -DISOEMP_SANITIZE=address,undefined -DISOEMP_BUILD_TESTS=OFF \
    ${ISOEMP_FUZZ_CMAKE_ARGS:-} >/dev/null
fi
# Every target links the engine library. ISOEMP_FUZZ_NO_BUILD=1 runs what is built.
# shellcheck disable=SC2046
[ -n "${ISOEMP_FUZZ_NO_BUILD:-}" ] ||
  cmake --build "$build" -j "$jobs" --target fuzz_make_seeds $(printf "fuzz_%s " "${targets[@]}")

# Seeds that must be made: C3D files from the test suite's writer.
mkdir -p "$build/seeds/c3d"
"$build/tests/fuzz/fuzz_make_seeds" "$build/seeds/c3d"

dict_of() {
  case "$1" in
    scene|batch) echo json ;; urdf) echo urdf ;; csv|joints) echo csv ;; trc) echo trc ;;
    bvh) echo bvh ;; mesh) echo mesh ;; *) echo "" ;;
  esac
}
seeds_of() {
  case "$1" in
    c3d) echo "$build/seeds/c3d" ;;
    csv) echo "tests/fuzz/seeds/csv assets/demos" ;;
    scene) echo "tests/fuzz/seeds/scene assets/scenes" ;;
    batch) echo "tests/fuzz/seeds/batch assets/batches" ;;
    urdf) echo "tests/fuzz/seeds/urdf assets/robots" ;;
    *) echo "tests/fuzz/seeds/$1" ;;
  esac
}

# ASan's leak checker on exit; UBSan reports are fatal (-fno-sanitize-recover).
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:allocator_may_return_null=1:detect_stack_use_after_return=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  dict="$(dict_of "$t")"
  args=(-max_total_time="$seconds" -timeout="${ISOEMP_FUZZ_TIMEOUT:-2}" -rss_limit_mb=2048 -max_len=65536
        -print_final_stats=1 -artifact_prefix="$artifacts/")
  [ -n "$dict" ] && args+=(-dict="tests/fuzz/dict/$dict.dict")
  [ -n "${ISOEMP_FUZZ_RUNS:-}" ] && args+=(-runs="$ISOEMP_FUZZ_RUNS")
  start=$SECONDS
  # shellcheck disable=SC2046
  if ${ISOEMP_FUZZ_NICE:-} "$build/tests/fuzz/fuzz_$t" "${args[@]}" "$corpus" $(seeds_of "$t") \
    "tests/fuzz/regressions/$t" 2>"$build/fuzz_$t.log"; then
    runs=$(grep -ao 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz_$t.log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz $t: ok, $runs executions in $((SECONDS - start)) s"
  else
    status=1
    echo "fuzz $t: FAILED (see $build/fuzz_$t.log; input in $artifacts/)"
    tail -n 30 "$build/fuzz_$t.log"
  fi
done
exit $status
