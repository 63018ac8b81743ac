#version 330 core
// The scene's layers in 3D: positions in scene units (x right, y up, z towards
// the viewer), moved by offset (a moving object's translation), projected by
// the camera.
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
uniform mat4 view_projection;
uniform vec3 offset;
out vec2 v_uv;
void main() {
  gl_Position = view_projection * vec4(position + offset, 1.0);
  v_uv = uv;
}
