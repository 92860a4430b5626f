include(GoogleTest)

# Tests mirror the source tree: core/ tests the library, cli/ runs the ctab binary
# as a user's script would.
add_executable(ctab_core_tests
  core/test_class_set.cpp
  core/test_color_table.cpp
  core/test_compensation.cpp
  core/test_circle_fit.cpp
  core/test_class_copy.cpp
  core/test_class_edit.cpp
  core/test_table_comparison.cpp
  core/test_correction_warp.cpp
  core/test_rolling_shutter_experiment.cpp
  core/test_color_detection_table.cpp
  core/test_cdt_format.cpp
  core/test_ctab_format.cpp
  core/test_c64_format.cpp
  core/test_c64_detection.cpp
  core/test_raw_format.cpp
  core/test_foreign_formats.cpp
  core/test_foreign_policies.cpp
  core/test_foreign_order.cpp
  core/test_foreign_damage.cpp
  core/test_table_io.cpp
  core/test_image.cpp
  core/test_lighting.cpp
  core/test_lighting_sweep.cpp
  core/test_row_kernels.cpp
  core/test_cpu_features.cpp
  core/test_segmentation.cpp
  core/test_segmentation_allocations.cpp
  core/segmentation_reference.cpp
  core/test_scene_renderer.cpp
  core/test_evaluation.cpp
  core/test_table_learning.cpp
  core/test_autocalibration.cpp
  core/test_click_samples.cpp
  core/test_calibration_sim.cpp
  core/test_default_table.cpp
  core/test_decoder_robustness.cpp
  core/test_editor_queries.cpp
  core/test_dab_selection.cpp
  core/test_live_capture.cpp
  core/test_live_sources.cpp
  core/test_input_limits.cpp
  core/test_file_stamps.cpp
  core/test_fuzz_regressions.cpp
  fuzz/fuzz_targets.cpp
)
# The row kernels are internal to the core; their tests reach into core/src.
target_include_directories(ctab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/core/src)
target_link_libraries(ctab_core_tests PRIVATE ctab_core ctab_opencv BZip2::BZip2 GTest::gtest_main)
target_compile_definitions(ctab_core_tests PRIVATE
  CTAB_SHARED_DIR="${CTAB_SHARED_DIR}"
  CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(ctab_core_tests DISCOVERY_TIMEOUT 60)

add_executable(ctab_cli_tests cli/test_cli.cpp cli/test_cli_segment.cpp cli/test_cli_quality.cpp
  cli/test_cli_conversion_reports.cpp cli/test_cli_autocal.cpp
  cli/test_cli_compensation.cpp cli/test_cli_video.cpp cli/test_cli_convert_options.cpp
  cli/test_cli_diff.cpp cli/test_cli_relight.cpp)
target_include_directories(ctab_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_cli_tests PRIVATE ctab_core ctab_opencv GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(ctab_cli_tests PRIVATE
  CTAB_SHARED_DIR="${CTAB_SHARED_DIR}"
  CTAB_BINARY="$<TARGET_FILE:ctab>"
  CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(ctab_cli_tests ctab)
gtest_discover_tests(ctab_cli_tests DISCOVERY_TIMEOUT 60)

# The editor, driven through its real window on Qt's offscreen platform.
set(CMAKE_AUTOMOC ON)
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "xvfb-run not found: the editor's tests run on the offscreen platform only")
endif()
foreach(name test_editor_painting test_editor_window test_editor_colour_space test_editor_motion test_editor_autosave
                test_editor_table_operations test_editor_classes test_editor_cdt
                test_editor_tables test_editor_across_tables test_document_histories
                test_editor_conversions test_editor_shortcuts test_editor_flows
                test_editor_calibrate test_editor_live test_editor_failures)
  add_executable(${name} ui/${name}.cpp ui/studio_test_support.h)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ui ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ctab_ui Qt5::Test nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             CTAB_BINARY="$<TARGET_FILE:ctab>")
  add_dependencies(${name} ctab)
  add_test(NAME ui.${name} COMMAND ${name})
  set_tests_properties(ui.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
  # The same tests on a real X server, where window activation and focus are real.
  if(XVFB_RUN)
    add_test(NAME ui.xvfb.${name}
             COMMAND ${XVFB_RUN} -a --server-args=-screen\ 0\ 1600x1000x24 $<TARGET_FILE:${name}>)
    set_tests_properties(ui.xvfb.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb" TIMEOUT 300)
  endif()
endforeach()

# The long session: 10,000 edits on the Nao frames of ../shared/data (offscreen only:
# it checks the document's history and memory, not the window system).
add_executable(test_editor_long_session ui/test_editor_long_session.cpp ui/studio_test_support.h)
target_include_directories(test_editor_long_session PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ui
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_editor_long_session PRIVATE ctab_ui Qt5::Test)
target_compile_definitions(test_editor_long_session PRIVATE CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                            CTAB_SHARED_DIR="${CTAB_SHARED_DIR}")
add_test(NAME ui.test_editor_long_session COMMAND test_editor_long_session)
set_tests_properties(ui.test_editor_long_session PROPERTIES
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 900)

# The live sources' test serves a stream over HTTP and writes videos with OpenCV.
find_package(Qt5 5.12 REQUIRED COMPONENTS Network)
target_link_libraries(test_editor_live PRIVATE Qt5::Network ctab_opencv)

add_executable(ctab_studio_cli_tests ui/test_studio_command_line.cpp)
target_include_directories(ctab_studio_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_studio_cli_tests PRIVATE ctab_core GTest::gtest_main)
target_compile_definitions(ctab_studio_cli_tests PRIVATE
  CTAB_SHARED_DIR="${CTAB_SHARED_DIR}"
  CTAB_STUDIO_BINARY="$<TARGET_FILE:ctab-studio>"
  CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(ctab_studio_cli_tests ctab-studio)
gtest_discover_tests(ctab_studio_cli_tests DISCOVERY_TIMEOUT 60)

# The editor as a child process (HELPER, on ctab_ui) and the GoogleTest program that
# starts it (TEST, on the core only), told the helper's path in the macro DEFINE.
function(add_editor_child_test TEST HELPER DEFINE)
  add_executable(${HELPER} ui/${HELPER}.cpp)
  target_include_directories(${HELPER} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${HELPER} PRIVATE ctab_ui)
  add_executable(${TEST} ${ARGN})
  target_include_directories(${TEST} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${TEST} PRIVATE ctab_core GTest::gtest_main)
  target_compile_definitions(${TEST} PRIVATE
    ${DEFINE}="$<TARGET_FILE:${HELPER}>"
    CTAB_SHARED_DIR="${CTAB_SHARED_DIR}"
    CTAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(${TEST} ${HELPER})
  gtest_discover_tests(${TEST} DISCOVERY_TIMEOUT 60)
endfunction()
# Crash recovery across processes: the editor as a child, killed and restarted.
add_editor_child_test(ctab_studio_recovery_tests studio_recovery_helper CTAB_RECOVERY_HELPER
                      ui/test_studio_recovery.cpp)
# Saves that fail (a full disk, a read-only folder) and saves killed mid-write.
add_editor_child_test(ctab_studio_save_tests studio_save_helper CTAB_SAVE_HELPER
                      ui/test_studio_saves.cpp)
