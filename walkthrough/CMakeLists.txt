# GLSL sources live in shaders/; they are compiled into the library as strings.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS shaders/stroke.vert shaders/stroke.frag
             shaders/scene.vert shaders/scene.frag shaders/scene_opaque.frag shaders/scene_water.frag shaders/brush.vert shaders/brush.frag shaders/shaders.h.in)
file(READ shaders/stroke.vert STROKE_VERT)
file(READ shaders/stroke.frag STROKE_FRAG)
file(READ shaders/scene.vert SCENE_VERT)
file(READ shaders/scene.frag SCENE_FRAG)
file(READ shaders/scene_opaque.frag SCENE_OPAQUE_FRAG)
file(READ shaders/scene_water.frag SCENE_WATER_FRAG)
file(READ shaders/brush.vert BRUSH_VERT)
file(READ shaders/brush.frag BRUSH_FRAG)
configure_file(shaders/shaders.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/walkthrough/shaders.h @ONLY)

inkflow_add_library(walkthrough
  SOURCES headless_gl.cpp gl_utils.cpp camera_controller.cpp stroke_renderer.cpp brush_renderer.cpp object_mesh.cpp gltf_export.cpp gltf_import.cpp screen_picking.cpp window_backend.cpp editor_frame.cpp flow_editor.cpp transfer_editor.cpp paint_editor.cpp scene_builder.cpp scene_gltf.cpp scene_renderer.cpp viewer.cpp
  PUBLIC_DEPS inkflow::core nlohmann_json::nlohmann_json opencv_core
  PRIVATE_DEPS OpenGL::OpenGL OpenGL::EGL opencv_imgproc opencv_imgcodecs opencv_photo CGAL::CGAL TinyGLTF::TinyGLTF glm::glm glfw PkgConfig::IMGUI)
target_include_directories(inkflow_walkthrough PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
