// Test fixture shared by the display and present tests: a WallConfig built from three corners.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "cavern/display/DisplayConfig.h"

namespace cavern::fixture {

// A wall named `name` (also its output) with the given corners (metres) and resolution; a
// degenerate corner set is a test failure.
inline WallConfig wallFromCorners(const std::string& name, Vec3d ll, Vec3d lr, Vec3d ul, int px = 1024,
                                  int py = 768) {
  WallConfig w;
  w.name = name;
  w.output = name;
  auto s = Screen::fromCorners(ll, lr, ul);
  EXPECT_TRUE(s.has_value()) << name;
  if (s) w.screen = *s;
  w.pixelWidth = px;
  w.pixelHeight = py;
  return w;
}

}  // namespace cavern::fixture
