// An application built against the installed cavern package: renders one frame of a display.
//   outside_app DISPLAY.json   prints "walls W views V covered C" (C: pixels not background)
#include <cstdio>
#include <cstdint>

#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/scene/DefaultScene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: outside_app DISPLAY.json\n");
    return 2;
  }
  const cavern::DisplayConfig display = cavern::loadDisplayConfig(argv[1]);
  const cavern::Scene scene = cavern::makeDefaultScene(display.up);
  cavern::FrameRenderer renderer(display, scene);
  cavern::Frame frame;
  renderer.render(display.viewer.defaultHead, frame);
  long covered = 0;
  for (const auto& v : frame.views) {
    for (float d : v.target.depth) covered += d > 0.0f;  // reversed-Z: 0 is background
  }
  std::printf("walls %zu views %zu covered %ld\n", display.walls.size(), frame.views.size(), covered);
  return covered > 0 ? 0 : 1;
}
