# The editor's widgets and document model: a library on ctab_core, linked by the
# ctab-studio main, its tests and its benchmark.
set(CMAKE_AUTOMOC ON)

add_library(ctab_ui STATIC
  document/editor_document.cpp
  document/editor_document_tables.cpp
  document/table_edit_command.cpp
  document/frame_library.cpp
  document/autosave.cpp
  preview/segmentation_preview.cpp
  preview/stage_statistics.cpp
  preview/motion_preview.cpp
  preview/comparison_preview.cpp
  panels/motion_panel.cpp
  render/class_overlay.cpp
  render/mask_outline.cpp
  tools/brush_state.cpp
  tools/image_brush_tool.cpp
  tools/slice_brush_tool.cpp
  tools/cdt_edge_tool.cpp
  views/view_transform.cpp
  views/image_canvas.cpp
  views/image_view_area.cpp
  views/slice_canvas.cpp
  views/slice_panel.cpp
  views/slice_overview.cpp
  panels/class_palette.cpp
  panels/class_button.cpp
  panels/brush_controls.cpp
  panels/statistics_panel.cpp
  panels/stage_times_panel.cpp
  panels/frame_strip.cpp
  panels/help_overlay.cpp
  dialogs/metadata_dialog.cpp
  dialogs/raw_format_dialog.cpp
  dialogs/copy_classes_dialog.cpp
  dialogs/table_name_dialog.cpp
  dialogs/conversion_dialog.cpp
  dialogs/import_classes_dialog.cpp
  dialogs/class_map_form.cpp
  dialogs/class_editor_dialog.cpp
  main_window.cpp
  main_window_actions.cpp
  main_window_files.cpp
  main_window_table.cpp
  main_window_tables.cpp
  studio_app.cpp
  # Headers with Q_OBJECT are listed so AUTOMOC finds them beside their sources.
  document/editor_document.h
  document/frame_library.h
  document/autosave.h
  preview/segmentation_preview.h
  preview/motion_preview.h
  preview/comparison_preview.h
  panels/motion_panel.h
  tools/brush_state.h
  tools/image_brush_tool.h
  tools/slice_brush_tool.h
  tools/cdt_edge_tool.h
  views/view_transform.h
  views/image_canvas.h
  views/image_view_area.h
  views/slice_canvas.h
  views/slice_panel.h
  views/slice_overview.h
  panels/class_palette.h
  panels/class_button.h
  panels/brush_controls.h
  panels/statistics_panel.h
  panels/stage_times_panel.h
  panels/frame_strip.h
  panels/help_overlay.h
  dialogs/metadata_dialog.h
  dialogs/raw_format_dialog.h
  dialogs/copy_classes_dialog.h
  dialogs/table_name_dialog.h
  dialogs/conversion_dialog.h
  dialogs/import_classes_dialog.h
  dialogs/class_map_form.h
  dialogs/class_editor_dialog.h
  main_window.h
)
target_include_directories(ctab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctab_ui PUBLIC ctab_core Qt5::Widgets)
