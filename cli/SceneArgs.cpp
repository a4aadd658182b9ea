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

Args parseWithSceneOptions(const std::vector<std::string>& argv, std::vector<std::string> valueOptions,
                           std::vector<std::string> flagOptions, const std::string& command) {
  valueOptions.insert(valueOptions.end(), SCENE_VALUE_OPTIONS.begin(), SCENE_VALUE_OPTIONS.end());
  flagOptions.insert(flagOptions.end(), SCENE_FLAG_OPTIONS.begin(), SCENE_FLAG_OPTIONS.end());
  Args args(argv, valueOptions, flagOptions, command);
  if (!args.flag("help") && !args.positional().empty())
    throw Error("cavern " + command + ": unexpected argument '" + args.positional()[0] + "' (see cavern " + command +
                " --help)");
  return args;
}

}  // namespace cavern::cli
