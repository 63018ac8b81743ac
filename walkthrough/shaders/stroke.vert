#version 330 core
// Stroke flesh and background quads: painting-pixel positions mapped to the view.
layout(location = 0) in vec2 position;  // painting pixels
layout(location = 1) in vec2 uv;        // texture coordinates into the painting
layout(location = 2) in float alpha;    // ink alpha
uniform vec4 view;                      // x, y, width, height of the painting rect shown
out vec2 v_uv;
out float v_alpha;
out vec2 v_position;  // the fragment's place in the painting (pixels), for the keep-out
void main() {
  vec2 ndc = (position - view.xy) / view.zw * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
  v_uv = uv;
  v_alpha = alpha;
  v_position = position;
}
