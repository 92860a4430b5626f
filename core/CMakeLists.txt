add_library(ctab_core STATIC
  src/class_set.cpp
  src/color_table.cpp
  src/color_detection_table.cpp
  src/file_io.cpp
  src/image.cpp
  src/image_decoding.cpp
  src/image_io.cpp
  src/segmentation_io.cpp
  src/scene_renderer.cpp
  src/evaluation.cpp
  src/table_learning.cpp
  src/autocalibration.cpp
  src/click_samples.cpp
  src/table_document.cpp
  src/table_io.cpp
  src/formats/c64_format.cpp
  src/formats/cdt_format.cpp
  src/formats/ctab_format.cpp
  src/formats/raw_format.cpp
  src/formats/base64.cpp
  src/formats/foreign_table.cpp
  src/formats/foreign_formats.cpp
  src/formats/ssl_vision_format.cpp
  src/formats/nubots_lut_format.cpp
  src/formats/nubots_yaml_format.cpp
  src/formats/runswift_nnmc_format.cpp
  src/formats/villa_col_format.cpp
  src/formats/naoth_c64_format.cpp
  src/formats/upenn_raw_format.cpp
  src/formats/nbites_mtb_format.cpp
  src/segmentation/pixel_classifier.cpp
  src/segmentation/row_kernels_c.cpp
  src/segmentation/cpu_features.cpp
  src/segmentation/row_kernels_dispatch.cpp
  src/segmentation/row_kernels_x86.cpp
  src/segmentation/segmenter.cpp
  src/segmentation/ambiguous_regions.cpp
  src/segmentation/mode_filter.cpp
  src/segmentation/final_regions.cpp
  src/segmentation/label_sweep_x86.cpp
  src/segmentation/blob_records.cpp
  src/segmentation/blob_records_x86.cpp
  src/segmentation/explain.cpp
  src/segmentation/segmentation_summary.cpp
  src/brush_sampling.cpp
  src/pixel_mask.cpp
  src/cell_histogram.cpp
  src/compensation/rotation.cpp
  src/compensation/rolling_shutter_motion.cpp
  src/compensation/recorded_grid.cpp
  src/compensation/correction_warp.cpp
  src/circle_fit.cpp
  src/ball_measurement.cpp
  src/motion_file.cpp
  src/class_copy.cpp
  src/class_edit.cpp
  src/table_comparison.cpp
  src/experiment/rolling_shutter_scene.cpp
  src/experiment/rolling_shutter_experiment.cpp
  src/experiment/rolling_shutter_report.cpp
)
target_include_directories(ctab_core PUBLIC include PRIVATE src)
target_link_libraries(ctab_core
  PUBLIC ctab_warnings Eigen3::Eigen
  PRIVATE ZLIB::ZLIB PNG::PNG JPEG::JPEG BZip2::BZip2 pugixml::pugixml yaml-cpp
          nlohmann_json::nlohmann_json ctab_opencv)
set_target_properties(ctab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
