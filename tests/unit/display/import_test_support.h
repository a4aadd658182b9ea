// Helpers shared by the display-import tests (import_*_test.cpp): finding a wall, a note, and comparing points.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "cavern/display/DisplayConfig.h"

namespace cavern {

// The wall called `name` in `cfg`, or nullptr when there is none.
inline const WallConfig* wall(const DisplayConfig& cfg, const std::string& name) {
  for (const WallConfig& w : cfg.walls)
    if (w.name == name) return &w;
  return nullptr;
}

// Whether one of the import's notes contains `part`.
inline bool hasNote(const DisplayConfig& cfg, const std::string& part) {
  for (const std::string& n : cfg.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// Expects each coordinate of `a` within `tol` of `b` (same unit as the points), labelled `what`.
inline void expectNear(const Vec3d& a, const Vec3d& b, double tol, const std::string& what = "") {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace cavern
