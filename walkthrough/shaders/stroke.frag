#version 330 core
// Ink is subtractive: a stroke darkens the background under it by its own
// darkening (painting / background, the "ratio" texture) times its alpha.
// Strokes are blended with MIN, so where flesh meshes overlap the darkest ink
// wins instead of compounding (a stroke at full ink in place gives back the
// painting exactly). The background pass draws the background as it is (mode 0).
in vec2 v_uv;
in float v_alpha;
uniform sampler2D image;       // background (mode 0) or ratio (mode 1)
uniform sampler2D background;  // for mode 1: the background under the fragment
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
  vec3 bg = texture(background, p / painting_size).rgb;
  colour = vec4(bg * mix(vec3(1.0), t, clamp(v_alpha, 0.0, 1.0)), 1.0);
}
