// Writes the glTF test scene to argv[1] (for the Khronos validator test).
#include <cstdio>

#include "tests/walkthrough/gltf_test_scene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_test_glb out.glb\n");
    return 2;
  }
  inkflow::GltfCamera cam;
  cam.position = {2, -1.5, 6};
  cam.target = {2, -1.5, 0};
  cam.aspect = 4.0 / 3.0;
  inkflow::write_glb(argv[1], inkflow::test::gltf_test_layers(), cam,
                     {{"generator", "inkflow tests"}, {"units_per_pixel", 0.01}});
  return 0;
}
