# libFuzzer targets, one executable per reader (bash build.sh fuzz builds them with
# clang into build-fuzz/: the whole core instrumented with
# -fsanitize=fuzzer-no-link,address,undefined, each target linked with -fsanitize=fuzzer).
set(CTAB_FUZZ_TARGETS
  ctab c64 raw cdt
  ssl_vision nubots_lut nubots_yaml runswift_nnmc runswift_bz2 ut_col nbites_mtb upenn_raw naoth_c64
  png jpeg bmp pgm_truth raw_frame
  truth_map class_map motion_json samples_json
  CACHE INTERNAL "The readers fuzzed")
foreach(target ${CTAB_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_main.cpp fuzz_targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE CTAB_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE ctab_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Seeds that no file of the repository provides (run by build.sh fuzz).
add_executable(fuzz_write_seeds write_seeds.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE ctab_core)
