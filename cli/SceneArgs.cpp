// Loads the scene named on the command line, or the embedded default scene.
#include "SceneArgs.h"

#include <sstream>

#include "cavern/base/Error.h"
#include "cavern/scene/DefaultScene.h"
#include "cavern/scene/GltfLoader.h"

namespace cavern::cli {

Scene loadSceneFromArgs(const Args& args, const DisplayConfig& display) {
  const auto file = args.value("scene");
  if (!file) {
    if (args.has("fit-size") || args.has("fit-centre") || args.flag("as-authored"))
      throw Error("--fit-size, --fit-centre and --as-authored apply to a --scene file; none was given");
    return makeDefaultScene(display.up);
  }
  Placement p;
  p.roomUp = display.up;
  p.asAuthored = args.flag("as-authored");
  p.boxSize = args.number("fit-size", 1.0);
  if (!(p.boxSize > 0)) throw Error("--fit-size must be a positive number of metres");
  if (auto c = args.value("fit-centre")) {
    std::istringstream in(*c);
    double x, y, z;
    if (!(in >> x >> y >> z)) throw Error("--fit-centre expects \"x y z\" in metres, got '" + *c + "'");
    p.boxCentre = Vec3d(x, y, z);
  }
  return loadGltf(*file, p);
}

}  // namespace cavern::cli
