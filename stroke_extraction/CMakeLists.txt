inkflow_add_library(stroke_extraction
  SOURCES
    extract_strokes.cpp ink_density.cpp ink_masses.cpp ink_segmentation.cpp skeletal_stroke_fit.cpp
    skeleton_graph.cpp stroke_overlay.cpp stroke_profile.cpp stroke_splitting.cpp stroke_tracing.cpp wash_stroke.cpp water_mask.cpp water_strokes.cpp
  PUBLIC_DEPS inkflow::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_ximgproc)
