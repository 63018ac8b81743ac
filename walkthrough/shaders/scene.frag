#version 330 core
// A layer's texture with its alpha (the object's cut-out, the water's mask).
// Still layers are cut-outs drawn nearest first: the transparent part is
// discarded so it leaves the depth buffer to the layers behind. Moving
// objects (blend = 1) are drawn last, blended, their alpha times opacity.
in vec2 v_uv;
uniform sampler2D image;  // the layer's texture (top row first)
uniform sampler2D mask;   // the water plane: alpha, while image is the animated water
uniform int use_mask;     // 1: image is a framebuffer (bottom row first), alpha from mask
uniform int blend;        // 1: a moving object, blended
uniform float opacity;    // a moving object's opacity
out vec4 colour;
void main() {
  vec4 c;
  if (use_mask == 1) {
    c = vec4(texture(image, vec2(v_uv.x, 1.0 - v_uv.y)).rgb, texture(mask, v_uv).r);
  } else {
    c = texture(image, v_uv);
  }
  if (blend == 1) {
    float a = c.a * opacity;
    if (a < 1.0 / 255.0) discard;
    colour = vec4(c.rgb, a);
    return;
  }
  if (c.a < 0.5) discard;
  colour = vec4(c.rgb, 1.0);
}
