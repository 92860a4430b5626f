add_executable(ctab_bench_table_io bench_table_io.cpp)
target_link_libraries(ctab_bench_table_io PRIVATE ctab_core benchmark::benchmark)
target_compile_definitions(ctab_bench_table_io PRIVATE CTAB_SHARED_DIR="${CTAB_SHARED_DIR}")

# The synthetic scene is shared with the CLI's and the tests' benchmarks of speed.
add_library(ctab_bench_scenes STATIC synthetic_scene.cpp cmvision_baseline.cpp)
target_include_directories(ctab_bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_bench_scenes PUBLIC ctab_core)

add_executable(ctab_bench_segmentation bench_segmentation.cpp)
target_link_libraries(ctab_bench_segmentation PRIVATE ctab_bench_scenes ctab_opencv benchmark::benchmark)
target_compile_definitions(ctab_bench_segmentation PRIVATE CTAB_SHARED_DIR="${CTAB_SHARED_DIR}")
# It compares the internal row kernels one by one.
target_include_directories(ctab_bench_segmentation PRIVATE ${CMAKE_SOURCE_DIR}/core/src)

# The editor's live loop through its real widgets (offscreen platform).
add_executable(ctab_bench_studio_live bench_studio_live.cpp)
target_link_libraries(ctab_bench_studio_live PRIVATE ctab_ui ctab_bench_scenes ctab_opencv
                                                     benchmark::benchmark)

# Rolling-shutter compensation: points, and the remap of a whole frame.
add_executable(ctab_bench_compensation bench_compensation.cpp)
target_link_libraries(ctab_bench_compensation PRIVATE ctab_bench_scenes benchmark::benchmark)

# The synthetic scenes as raw frames and tables, for `ctab bench` on the same input.
add_executable(ctab_write_bench_scenes write_bench_scenes.cpp)
target_link_libraries(ctab_write_bench_scenes PRIVATE ctab_bench_scenes)

# The brush's dab: the pixels it takes and their colours (issue 19).
add_executable(ctab_bench_brush bench_brush.cpp)
target_link_libraries(ctab_bench_brush PRIVATE ctab_bench_scenes benchmark::benchmark)

# A first table from clicks (issue 22).
add_executable(ctab_bench_autocal bench_autocal.cpp)
target_link_libraries(ctab_bench_autocal PRIVATE ctab_core ctab_bench_scenes benchmark::benchmark)
