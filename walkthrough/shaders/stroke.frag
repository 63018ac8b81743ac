#version 330 core
// Ink is subtractive: a stroke multiplies the colour under it by its own
// darkening (painting / background, the "ratio" texture) raised by its alpha
// towards 1, mix(1, ratio, alpha); the framebuffer blends by multiplication,
// so overlapping ink layers compound and a stroke at full ink in place over
// the background gives back the painting exactly. The background pass draws
// the background as it is (mode 0). No ink lands on the keep-out mask's
// pixels (obstacles, still ink): there a stroke multiplies by 1, so they keep
// the background. Where n strokes overlap in their painted places each
// carries ratio^(1/n), so in place they give back the painting once.
in vec2 v_uv;
in float v_alpha;
in vec2 v_position;
uniform sampler2D image;      // background (mode 0) or ratio (mode 1)
uniform usampler2D keep_out;  // painting pixels, non-zero = no ink (mode 1)
uniform int has_keep_out;     // 0 = no mask bound
uniform int mode;             // 0 = background, 1 = ink
out vec4 colour;
void main() {
  if (mode == 0) {
    colour = vec4(texture(image, v_uv).rgb, 1.0);
    return;
  }
  // The painting pixel under the fragment's centre: the one a quad of that
  // pixel would cover.
  if (has_keep_out != 0) {
    ivec2 size = textureSize(keep_out, 0);
    ivec2 p = clamp(ivec2(floor(v_position)), ivec2(0), size - 1);
    if (texelFetch(keep_out, p, 0).r != 0u) {
      colour = vec4(1.0);
      return;
    }
  }
  // Strokes overlapping in their painted places share the darkening there:
  // the ratio texture's alpha holds how many (as n / 255, 255 = one when unset).
  vec4 texel = texture(image, v_uv);
  float n = floor(texel.a * 255.0 + 0.5);
  if (n >= 255.0 || n < 1.0) n = 1.0;
  vec3 t = pow(max(texel.rgb, vec3(1.0 / 512.0)), vec3(1.0 / n));
  colour = vec4(mix(vec3(1.0), t, clamp(v_alpha, 0.0, 1.0)), 1.0);
}
