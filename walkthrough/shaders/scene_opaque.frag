#version 330 core
// An opaque layer (the background): its texture as it is. No discard, so
// CPU GL can reject what nearer layers hide before shading it.
in vec2 v_uv;
uniform sampler2D image;  // the layer's texture (top row first)
out vec4 colour;
void main() {
  colour = vec4(texture(image, v_uv).rgb, 1.0);
}
