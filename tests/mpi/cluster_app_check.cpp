// An application whose scene edit depends on something only rank 0 knows (a random seed): shared
// through AppFrame::shareFromRoot the cluster runs (exit 0); with --diverge each rank uses its own
// seed and rank 0 must end the job naming the rank whose scene differs.
//   mpirun -np N cluster_app_check DISPLAY.json OUT [--diverge]
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "cavern/app/AppRuntime.h"
#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/Shapes.h"

namespace {

class SeededBox final : public cavern::Application {
public:
  explicit SeededBox(bool share) : mShare(share) {}
  void init(cavern::AppContext& ctx) override { mMesh = ctx.edits.addMesh(cavern::makeBox(cavern::Vec3d(0.1))); }
  void update(const cavern::AppFrame& f, cavern::SceneEdits& edits) override {
    if (f.frame != 1) return;
    // A different seed on every process (rank-local entropy), unless rank 0's is shared.
    std::vector<uint8_t> seed(4);
    const uint32_t r = std::random_device{}();
    std::memcpy(seed.data(), &r, 4);
    if (mShare) f.shareFromRoot(seed);
    uint32_t v = 0;
    std::memcpy(&v, seed.data(), 4);
    const double x = -1.0 + 2.0 * double(v % 1000) / 1000.0;
    edits.addInstance(mMesh, glm::translate(cavern::Mat4d(1.0), cavern::Vec3d(x, 1.2, -0.5)), "seeded box");
  }

private:
  bool mShare;
  int mMesh = -1;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: cluster_app_check DISPLAY.json OUT [--diverge]\n");
    return 2;
  }
  try {
    cavern::AppOptions o;
    o.display = cavern::loadDisplayConfig(argv[1]);
    o.scene = cavern::makeDefaultScene(o.display.up);
    o.out = argv[2];
    o.headless = true;
    o.frameClock = true;
    o.frames = 3;
    o.threads = 1;
    o.quiet = true;
    o.desktopWand = false;
    o.cluster = cavern::startClusterNode(o.display, cavern::ClusterNodeOptions{});
    SeededBox app(!(argc > 3 && std::string(argv[3]) == "--diverge"));
    return cavern::runApplication(app, std::move(o));
  } catch (const cavern::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
