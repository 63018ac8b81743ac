# The pipelines: the stages composed into the jobs users run (animate, scene,
# shot, view). The commands, the tests and the bench all link this one library.
inkflow_add_library(pipeline
  SOURCES animation_pipeline.cpp scan_scale.cpp frame_renderer.cpp scene_pipeline.cpp input_checks.cpp output_size.cpp camera_tour.cpp video_outputs.cpp transfer_pipeline.cpp paint_pipeline.cpp paint_animation.cpp edit_pipeline.cpp paint_edit_pipeline.cpp
  PUBLIC_DEPS inkflow::core inkflow::stroke_extraction inkflow::walkthrough
  PRIVATE_DEPS opencv_imgproc)
