// Demo: cavern as a library — load a display, build the default scene, render one frame for a head
// pose and print what every wall and eye saw (the smallest program that drives the whole engine).
//
//   demo_one_frame [display.json] ["px py pz qw qx qy qz"]
#include <cstdio>
#include <sstream>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/math/Quaternion.h"
#include "cavern/scene/DefaultScene.h"

int main(int argc, char** argv) {
  using namespace cavern;
  try {
    const DisplayConfig display = loadDisplayConfig(argc > 1 ? argv[1] : CAVERN_SOURCE_DIR "/display_configs/cave4.json");
    Pose head = display.viewer.defaultHead;
    if (argc > 2) {
      std::istringstream in(argv[2]);
      double v[7];
      for (double& x : v)
        if (!(in >> x)) throw Error("head pose: expected \"px py pz qw qx qy qz\"");
      const auto q = normalizedRotation(Quatd(v[3], v[4], v[5], v[6]));
      if (!q) throw Error("head pose: the quaternion is zero or not finite");
      head = Pose{Vec3d(v[0], v[1], v[2]), *q};
    }
    const Scene scene = makeDefaultScene(display.up);
    FrameRenderer renderer(display, scene, FrameRendererOptions{2});
    Frame frame;
    renderer.render(head, frame);
    std::printf("%s: %zu views in %.2f ms\n", display.name.c_str(), frame.views.size(), frame.renderMs);
    for (const WallEyeView& v : frame.views) {
      size_t covered = 0;
      for (uint32_t id : v.target.id) covered += id != raster::NO_PRIMITIVE;
      std::printf("  %-10s %-5s %s  %4dx%-4d  %6.2f ms  %7llu triangles  %5.1f %% covered\n",
                  display.walls[v.wall].name.c_str(), std::string(eyeName(v.eye)).c_str(),
                  v.view.visible ? "visible    " : "not visible", v.target.width, v.target.height, v.renderMs,
                  static_cast<unsigned long long>(v.stats.trianglesRasterized),
                  100.0 * covered / std::max<size_t>(1, v.target.id.size()));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demo_one_frame: %s\n", e.what());
    return 1;
  }
}
