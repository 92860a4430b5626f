# The CLI's commands form a library so that main stays thin.
add_library(ctab_cli STATIC
  cli/command_convert.cpp
  cli/command_info.cpp
)
target_include_directories(ctab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_cli PUBLIC ctab_core CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(ctab ctab_main.cpp)
target_link_libraries(ctab PRIVATE ctab_cli)
