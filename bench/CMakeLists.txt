add_executable(ctab_bench_table_io bench_table_io.cpp)
target_link_libraries(ctab_bench_table_io PRIVATE ctab_core benchmark::benchmark)
target_compile_definitions(ctab_bench_table_io PRIVATE CTAB_SHARED_DIR="${CTAB_SHARED_DIR}")
