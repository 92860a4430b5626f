# Third-party libraries, all from Debian's packages (build.sh installs them).

find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)

if(CTAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CTAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
