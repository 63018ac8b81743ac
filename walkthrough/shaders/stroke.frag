#version 330 core
// Ink is subtractive: a stroke multiplies the colour under it by its own
// darkening (painting / background, the "ratio" texture) raised by its alpha
// towards 1, mix(1, ratio, alpha); the framebuffer blends by multiplication,
// so overlapping ink layers compound and a stroke at full ink in place over
// the background gives back the painting exactly. The background pass draws
// the background as it is (mode 0). No ink is drawn where the background's
// alpha is 0 (obstacles).
in vec2 v_uv;
in float v_alpha;
uniform sampler2D image;       // background (mode 0) or ratio (mode 1)
uniform sampler2D background;  // for mode 1: the background under the fragment; alpha 0 = keep out
uniform vec4 view;             // painting rect shown: x, y, width, height
uniform vec2 viewport;         // framebuffer size, pixels
uniform vec2 painting_size;    // painting size, pixels
uniform int mode;              // 0 = background, 1 = ink
out vec4 colour;
void main() {
  vec3 t = texture(image, v_uv).rgb;
  if (mode == 0) {
    colour = vec4(t, 1.0);
    return;
  }
  vec2 f = gl_FragCoord.xy / viewport;
  vec2 p = vec2(view.x + f.x * view.z, view.y + (1.0 - f.y) * view.w);
  vec4 under = texture(background, p / painting_size);
  if (under.a < 0.5) discard;  // no ink inside obstacles
  colour = vec4(mix(vec3(1.0), t, clamp(v_alpha, 0.0, 1.0)), 1.0);
}
