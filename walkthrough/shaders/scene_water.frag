#version 330 core
// The flow plane where it is wholly water: the animated water texture (a
// framebuffer, bottom row first) with no cut-out, so CPU GL can reject what
// nearer layers hide before shading it.
in vec2 v_uv;
uniform sampler2D image;
out vec4 colour;
void main() {
  colour = vec4(texture(image, vec2(v_uv.x, 1.0 - v_uv.y)).rgb, 1.0);
}
