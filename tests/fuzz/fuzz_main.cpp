// One libFuzzer program per reader: CTAB_FUZZ_TARGET names which (tests/fuzz/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.h"

#ifndef CTAB_FUZZ_TARGET
#error "CTAB_FUZZ_TARGET names the reader this program fuzzes"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!ctab::fuzz::runReader(CTAB_FUZZ_TARGET, data, size)) {
    std::fprintf(stderr, "no reader named %s\n", CTAB_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}
