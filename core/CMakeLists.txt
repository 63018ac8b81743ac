inkflow_add_library(core
  SOURCES
    atomic_file.cpp bspline.cpp geometry.cpp image_io.cpp json_io.cpp json_lines.cpp
    project.cpp skeletal_deform.cpp stroke_io.cpp options_schema.cpp random_stream.cpp polygon_mask.cpp brush_mask.cpp project_history.cpp edit_gestures.cpp edit_session.cpp regions.cpp kept_components.cpp scissors_outline.cpp idw_heights.cpp
    video_writer.cpp video_reader.cpp icc_profile.cpp stage_cache.cpp
    painterly/cleaned_sobel.cpp painterly/paint_regions.cpp painterly/brush_strokes.cpp painterly/bristle_brush.cpp painterly/paint_config.cpp painterly/density_control.cpp painterly/stroke_animation.cpp
    transfer/poisson_blend.cpp transfer/stroke_transform.cpp transfer/group_transfer.cpp transfer/group_fill.cpp
    synth/synthetic_flow.cpp synth/synthetic_painting.cpp
    field/flow_grid.cpp field/pressure_multigrid.cpp field/stable_fluids.cpp field/initial_field.cpp
    field/singularities.cpp field/circulating_regions.cpp field/arc_strokes.cpp field/harmonic_whirl.cpp field/tensor_smoothing.cpp
    animation/snake_advection.cpp animation/pattern_groups.cpp animation/group_picture.cpp animation/ink_fading.cpp animation/stroke_track.cpp animation/stroke_timeline.cpp animation/destined_region.cpp animation/whirl_tracks.cpp animation/background.cpp animation/texture_fill.cpp animation/texture_flow.cpp animation/stroke_mesh.cpp animation/boat_wake.cpp
    field/thin_plate_rbf.cpp field/region_rbf_field.cpp field/vortex_particles.cpp field/painterly_fluid.cpp field/hybrid_field.cpp field/gradient_field.cpp field/horn_schunck.cpp
    field/laplacian_smoothing.cpp field/build_field.cpp field/field_picture.cpp field/field_io.cpp
  PUBLIC_DEPS opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_photo Eigen3::Eigen CGAL::CGAL TBB::tbb
               OpenImageIO::OpenImageIO PkgConfig::FFMPEG)
