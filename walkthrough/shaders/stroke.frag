#version 330 core
// Ink is subtractive: a stroke multiplies what lies under it by its own
// darkening (painting / background, the "ratio" texture), by its alpha.
// The background pass draws the background texture as it is (mode 0).
in vec2 v_uv;
in float v_alpha;
uniform sampler2D image;
uniform int mode;  // 0 = background, 1 = ink
out vec4 colour;
void main() {
  vec3 t = texture(image, v_uv).rgb;
  colour = vec4(mode == 0 ? t : mix(vec3(1.0), t, clamp(v_alpha, 0.0, 1.0)), 1.0);
}
