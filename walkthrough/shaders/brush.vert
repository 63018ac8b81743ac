#version 330 core
// Painterly brush strokes: triangle strips along each stroke's spine.
layout(location = 0) in vec2 position;  // painting pixels
layout(location = 1) in vec2 uv;        // u along the stroke, v across it
layout(location = 2) in vec3 colour;    // RGB in [0, 1]
layout(location = 3) in float alpha;    // the stroke's alpha
layout(location = 4) in float layer;    // brush texture index
uniform vec4 view;                      // x, y, width, height of the painting rect shown
out vec2 v_uv;
out vec3 v_colour;
out float v_alpha;
flat out float v_layer;
void main() {
  vec2 ndc = (position - view.xy) / view.zw * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
  v_uv = uv;
  v_colour = colour;
  v_alpha = alpha;
  v_layer = layer;
}
