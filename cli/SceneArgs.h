// Scene selection shared by replay and render: --scene, --as-authored, --fit-size, --fit-centre.
#pragma once

#include "Args.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/scene/Scene.h"

namespace cavern::cli {

inline constexpr const char* SCENE_OPTIONS_HELP =
    "  --scene FILE     glTF 2.0 scene (.gltf/.glb); default: the embedded default scene\n"
    "  --as-authored    use the file's coordinates unchanged (metres, no fitting)\n"
    "  --fit-size M     fit the model's largest extent to M metres (default 1)\n"
    "  --fit-centre \"x y z\"  centre of the fitted box in the room (default 0 0 0)\n";

// The value options these flags take (append to a command's option list).
inline const std::vector<std::string> SCENE_VALUE_OPTIONS = {"scene", "fit-size", "fit-centre"};
inline const std::vector<std::string> SCENE_FLAG_OPTIONS = {"as-authored"};

Scene loadSceneFromArgs(const Args& args, const DisplayConfig& display);

// Parses the arguments of a command that also takes the scene options (added to the given value
// and flag options); a positional argument is an error naming the command.
Args parseWithSceneOptions(const std::vector<std::string>& argv, std::vector<std::string> valueOptions,
                           std::vector<std::string> flagOptions, const std::string& command);

}  // namespace cavern::cli
