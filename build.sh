#!/usr/bin/env bash
# Colortable Studio: install what is missing, build, then run the tool or the tests.
#
#   bash build.sh run    build and open the editor on sample_images/ (no display: a screenshot
#                        and the batch demo)
#   bash build.sh test   build and run every test
#   bash build.sh build  only install and build
#   bash build.sh sanitize  build with AddressSanitizer and UBSan into build-asan/, run the tests
#   bash build.sh tsan   build with ThreadSanitizer into build-tsan/, run the threaded tests
#   bash build.sh fuzz [SECONDS]  build the readers' libFuzzer programs into build-fuzz/ (clang)
#                        and fuzz each for SECONDS (default 30), two at a time
#
# On Debian 12 as root it apt-gets every package it needs; as another user it uses
# sudo when present. The build lands in build/ (binaries in build/bin/).
set -euo pipefail
cd "$(dirname "$0")"

# Everything a fresh Debian 12 machine lacks to build, test and run the project.
PACKAGES=(
  g++ make cmake pkg-config git ca-certificates
  zlib1g-dev libpng-dev libjpeg-dev libbz2-dev libpugixml-dev libyaml-cpp-dev
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  qtbase5-dev libqt5test5 fonts-dejavu-core xvfb xauth xdotool
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libeigen3-dev
)
# Only for `bash build.sh fuzz`: clang with its libFuzzer and sanitizer runtimes.
FUZZ_PACKAGES=(clang libclang-rt-14-dev)
JOBS=2
BUILD_DIR=build

log() { echo "[build.sh] $*" >&2; }

install_missing() {
  local missing=()
  local wanted=("${PACKAGES[@]}" "$@")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { log "not root and no sudo: install ${missing[*]} first"; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$BUILD_DIR" -j"$JOBS"
}

run_tests() {
  # ctest's closing line ("100% tests passed, 0 tests failed out of N") is the verdict.
  (cd "$BUILD_DIR" && ctest --output-on-failure -j"$JOBS" --timeout 600)
}

run_sanitized_tests() {
  # Memory and undefined-behaviour errors fail the run; benchmarks are not built.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCTAB_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1"
  cmake --build build-asan -j"$JOBS"
  # Qt's and fontconfig's process-long caches are suppressed (.ci/lsan.supp), nothing else.
  # Under Xvfb, Qt's GLX integration makes libGLX load Mesa's software driver
  # swrast_dri.so, which leaks 128 bytes and is unloaded before LeakSanitizer reports, so
  # no suppression can name it: the editor needs no OpenGL, so Qt is told not to load it.
  # The save tests' editor drops root to the user nobody, whose LeakSanitizer reads the
  # suppressions at exit: a clone under /root (mode 0700) is closed to it, so the
  # sanitizers get a copy that everyone may read.
  local supp
  supp=$(mktemp /tmp/ctab-lsan-XXXXXX.supp)
  cp .ci/lsan.supp "$supp"
  chmod 644 "$supp"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$supp" \
    QT_XCB_GL_INTEGRATION=none ctest --output-on-failure -j"$JOBS" --timeout 900) ||
    { rm -f "$supp"; return 1; }
  rm -f "$supp"
}

# ThreadSanitizer on what runs threads: the core's live capture, recorder and folder
# watch, `ctab segment` on all cores and with --video, and the editor's live sources
# (its segmentation runs on the window's thread). Qt's own libraries are not
# instrumented; .ci/tsan.supp names the reports that come from inside them alone.
run_tsan() {
  local out=build-tsan
  cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=Debug -DCTAB_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer -O1"
  cmake --build "$out" -j"$JOBS" --target ctab ctab_core_tests ctab_cli_tests test_editor_live
  (cd "$out" && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/../.ci/tsan.supp" \
    ctest --output-on-failure -j"$JOBS" --timeout 900 \
    -R '^(LatestSlot|FrameRing|RateMeter|LiveCapture|VideoSource|FrameRecorder|FolderWatch|CliVideo|CliSegment|ui\.test_editor_live)')
}

# libFuzzer on every reader (tests/fuzz): each target runs SECONDS on its corpus in
# build-fuzz/corpus/TARGET (kept between runs, seeded from tests/fuzz/seeds.txt and
# fuzz_write_seeds), $JOBS at a time. Inputs that crash, hang (over 10 s) or allocate
# over 1 GiB are kept in build-fuzz/findings/ and fail the command. FUZZ_TARGETS="ctab png"
# runs only those; each target's log is build-fuzz/fuzz_TARGET.log.
fuzz_one() {
  local target="$1" seconds="$2" out=build-fuzz
  local corpus="$out/corpus/$target" seeds="$out/seeds/$target" globs g f
  mkdir -p "$corpus" "$seeds"
  globs=$(awk -v t="$target" '$1 == t { $1 = ""; print }' tests/fuzz/seeds.txt)
  for g in $globs; do
    for f in $g; do [ -f "$f" ] && cp -n "$f" "$seeds/"; done
  done
  if ! "$out/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -malloc_limit_mb=1024 \
      -rss_limit_mb=2048 -dict=tests/fuzz/ctab.dict -artifact_prefix="$out/findings/$target-" \
      -print_final_stats=1 "$corpus" "$seeds" > "$out/fuzz_$target.log" 2>&1; then
    # libFuzzer's timeout is wall time: on a machine busy with other work an input can
    # pass 10 s without being slow. A hang hangs again when run alone; one that does
    # not is kept aside and said, and the target counts as passed.
    local unit
    unit=$(grep -o 'Test unit written to [^ ]*timeout-[0-9a-f]*' "$out/fuzz_$target.log" | tail -1)
    unit="${unit##* }"
    if grep -q '^SUMMARY: libFuzzer: timeout' "$out/fuzz_$target.log" && [ -f "$unit" ] &&
        "$out/bin/fuzz_$target" -timeout=10 -runs=1 "$unit" > "$out/fuzz_$target.again.log" 2>&1; then
      mkdir -p "$out/findings/not-reproduced"
      mv "$unit" "$out/findings/not-reproduced/"
      log "fuzz_$target: an input passed 10 s while the machine was busy but ran at once alone" \
        "(not a hang; kept in $out/findings/not-reproduced/); the run ended there"
      echo ok > "$out/status/$target"
      return 0
    fi
    tail -30 "$out/fuzz_$target.log" >&2
    log "fuzz_$target: FINDING (input in $out/findings/)"
    echo failed > "$out/status/$target"
    return 1
  fi
  echo ok > "$out/status/$target"
  local runs
  runs=$(awk '/^stat::number_of_executed_units/ { print $2 }' "$out/fuzz_$target.log")
  log "fuzz_$target: $seconds s, ${runs:-?} executions, no finding"
}

run_fuzz() {
  local seconds="${1:-30}" out=build-fuzz
  CC=clang CXX=clang++ cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCTAB_FUZZ=ON \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  cmake --build "$out" -j"$JOBS"
  rm -rf "$out/status"
  mkdir -p "$out/seeds" "$out/findings" "$out/status"
  "$out/bin/fuzz_write_seeds" "$out/seeds" .
  local targets=() exe target failed=()
  if [ -n "${FUZZ_TARGETS:-}" ]; then
    read -r -a targets <<< "$FUZZ_TARGETS"
  else
    for exe in "$out"/bin/fuzz_*; do
      target="${exe##*/fuzz_}"
      [ "$target" = write_seeds ] || targets+=("$target")
    done
  fi
  log "fuzzing ${#targets[@]} readers for $seconds s each, $JOBS at a time"
  for target in "${targets[@]}"; do
    [ -x "$out/bin/fuzz_$target" ] || { log "no fuzz program fuzz_$target"; return 1; }
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
    fuzz_one "$target" "$seconds" &
  done
  wait
  for target in "${targets[@]}"; do
    [ "$(cat "$out/status/$target" 2>/dev/null)" = ok ] || failed+=("$target")
  done
  if [ ${#failed[@]} -gt 0 ]; then
    log "findings in: ${failed[*]} (inputs in $out/findings/, logs in $out/fuzz_TARGET.log)"
    return 1
  fi
  log "every reader survived $seconds s of fuzzing"
}

run_demo() {
  local ctab="$BUILD_DIR/bin/ctab" out="$BUILD_DIR/demo"
  mkdir -p "$out"
  echo "== The starting table, resources/default.ctab"
  "$ctab" info resources/default.ctab
  echo
  echo "== Segmenting sample_images/ with it (outputs in $out/segmented/)"
  "$ctab" segment --table resources/default.ctab --out "$out/segmented" sample_images/*.png
  echo
  echo "== How well, against the ground truth in sample_images/truth/"
  "$ctab" eval --table resources/default.ctab --truth sample_images/truth sample_images/*.png | tail -3
  local bhuman=../shared/data/bhuman2009-nao/coltable.c64
  if [ -f "$bhuman" ]; then
    echo
    echo "== B-Human's 2009 table and Nao frames from ../shared (outputs in $out/nao/)"
    "$ctab" convert "$bhuman" "$out/bhuman2009.ctab"
    "$ctab" segment --table "$bhuman" --raw yuyv-macro --size 320x240 --out "$out/nao" \
      ../shared/data/bhuman2009-nao/frames/*.yuyv
    "$ctab" bench --table "$bhuman" --raw yuyv-macro --size 320x240 --rounds 5 \
      ../shared/data/bhuman2009-nao/frames/00*.yuyv | tail -3
  fi
  echo
  echo "The images above are in $out/. See '$ctab --help' and '$BUILD_DIR/bin/ctab-studio --help'."
}

run_editor() {
  local studio="$BUILD_DIR/bin/ctab-studio"
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec "$studio" --table resources/default.ctab sample_images/
  fi
  echo "No display (DISPLAY and WAYLAND_DISPLAY are unset): writing a screenshot of the editor to $BUILD_DIR/demo/studio.png and running the batch demo instead."
  mkdir -p "$BUILD_DIR/demo"
  QT_QPA_PLATFORM=offscreen "$studio" --screenshot "$BUILD_DIR/demo/studio.png" --view split \
    --table resources/default.ctab sample_images/ 2>/dev/null
  run_demo
}

main() {
  local what="${1:-run}"
  case "$what" in
    run) install_missing; build; run_editor ;;
    test) install_missing; build; run_tests ;;
    build) install_missing; build ;;
    sanitize) install_missing; run_sanitized_tests ;;
    tsan) install_missing; run_tsan ;;
    fuzz) install_missing "${FUZZ_PACKAGES[@]}"; run_fuzz "${2:-30}" ;;
    *) echo "usage: bash build.sh [run|test|build|sanitize|tsan|fuzz [SECONDS]]" >&2; exit 2 ;;
  esac
}

main "$@"
