inkflow_add_library(walkthrough
  SOURCES headless_gl.cpp
  PUBLIC_DEPS inkflow::core
  PRIVATE_DEPS OpenGL::OpenGL OpenGL::EGL opencv_imgproc)
