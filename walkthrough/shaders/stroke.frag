#version 330 core
// Ink is subtractive: a stroke multiplies the colour under it by its own
// darkening (painting / background, the "ratio" texture) raised by its alpha
// towards 1, mix(1, ratio, alpha); the framebuffer blends by multiplication,
// so overlapping ink layers compound and a stroke at full ink in place over
// the background gives back the painting exactly. The background pass draws
// the background as it is (mode 0); after the ink, the obstacles' pixels are
// drawn again from the background (mode 0 on the keep-out quads), so no ink
// remains inside obstacles. Where n strokes overlap in their painted places
// each carries ratio^(1/n), so in place they give back the painting once.
in vec2 v_uv;
in float v_alpha;
uniform sampler2D image;  // background (mode 0) or ratio (mode 1)
uniform int mode;         // 0 = background (and keep-out), 1 = ink
out vec4 colour;
void main() {
  vec3 t = texture(image, v_uv).rgb;
  if (mode == 0) {
    colour = vec4(t, 1.0);
    return;
  }
  // Strokes overlapping in their painted places share the darkening there:
  // the ratio texture's alpha holds how many (as n / 255, 255 = one when unset).
  vec4 texel = texture(image, v_uv);
  float n = floor(texel.a * 255.0 + 0.5);
  if (n >= 255.0 || n < 1.0) n = 1.0;
  t = pow(max(t, vec3(1.0 / 512.0)), vec3(1.0 / n));
  colour = vec4(mix(vec3(1.0), t, clamp(v_alpha, 0.0, 1.0)), 1.0);
}
