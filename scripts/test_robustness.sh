#!/usr/bin/env bash
# Robustness checks run by scripts/test.sh: the whole test suite under AddressSanitizer and
# UndefinedBehaviorSanitizer (clang), then each libFuzzer target for a bounded time.
#   HEAVE_FUZZ_SECONDS (default 30) per target.
source "$(dirname "$0")/lib.sh"
apt_ensure clang libclang-rt-14-dev llvm
seconds="${HEAVE_FUZZ_SECONDS:-30}"

asan="$HEAVE_ROOT/build-asan"
cmake -S "$HEAVE_ROOT" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DHEAVE_SANITIZE=address,undefined -DHEAVE_BUILD_BENCH=OFF >/dev/null
cmake --build "$asan" -j "$(nproc)"
(cd "$asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$(nproc)" --timeout 900)
echo "heave: sanitizer suite passed"

fuzz="$HEAVE_ROOT/build-fuzz"
cmake -S "$HEAVE_ROOT" -B "$fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DHEAVE_FUZZ=ON -DHEAVE_BUILD_TESTS=OFF -DHEAVE_BUILD_BENCH=OFF >/dev/null
cmake --build "$fuzz" -j "$(nproc)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for target in "$fuzz"/fuzz/heave_fuzz_*; do
  name="${target##*/heave_fuzz_}"
  mkdir -p "$work/$name"
  cp "$HEAVE_ROOT/fuzz/corpus/$name"/* "$work/$name/"
  # A target's own dictionary (fuzz/<name>.dict, the mission files' words for import) or the request vocabulary.
  dict="$HEAVE_ROOT/fuzz/$name.dict"
  [ -f "$dict" ] || dict="$HEAVE_ROOT/fuzz/json.dict"
  echo "heave: fuzzing $name for ${seconds}s"
  "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -dict="$dict" -print_final_stats=1 "$work/$name" 2>&1 | tail -n 12
  test "${PIPESTATUS[0]}" -eq 0
done
echo "heave: fuzzing found nothing"
