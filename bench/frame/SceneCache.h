// A raw binary copy of a loaded Scene, so benchmarks can run under valgrind without the image
// libraries the glTF loader links (libhwy's start-up code uses RDTSCP, which valgrind 3.19 lacks).
#pragma once

#include <filesystem>

#include "cavern/scene/Scene.h"

namespace cavern::bench {

void writeSceneCache(const Scene& scene, const std::filesystem::path& file);
Scene readSceneCache(const std::filesystem::path& file);

}  // namespace cavern::bench
