# The CLI's commands form a library so that main stays thin.
add_library(ctab_cli STATIC
  cli/command_convert.cpp
  cli/command_diff.cpp
  cli/command_info.cpp
  cli/command_segment.cpp
  cli/command_bench.cpp
  cli/command_render.cpp
  cli/command_eval.cpp
  cli/command_learn.cpp
  cli/command_experiment.cpp
  cli/command_compensate.cpp
  cli/command_autocal.cpp
  cli/command_calibrate_sim.cpp
  cli/command_relight.cpp
  cli/number_list.cpp
  cli/truth_input.cpp
  cli/frame_input.cpp
  cli/segment_options.cpp
  cli/segment_video.cpp
)
target_include_directories(ctab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_cli PUBLIC ctab_core CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

add_executable(ctab ctab_main.cpp)
target_link_libraries(ctab PRIVATE ctab_cli)

# The editor: a thin main on ui/'s library.
add_executable(ctab-studio studio_main.cpp)
target_link_libraries(ctab-studio PRIVATE ctab_ui)
