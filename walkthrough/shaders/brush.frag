#version 330 core
// A brush stroke's paint: its colour with the brush texture's alpha times
// the stroke's, blended over what lies below (source-over). Mode 1 draws
// white paint for the coverage pass.
in vec2 v_uv;
in vec3 v_colour;
in float v_alpha;
flat in float v_layer;
uniform sampler2DArray brushes;
uniform int mode;  // 0 = paint, 1 = coverage (white)
out vec4 colour;
void main() {
  float a = texture(brushes, vec3(v_uv, v_layer)).r * v_alpha;
  colour = vec4(mode == 1 ? vec3(1.0) : v_colour, a);
}
