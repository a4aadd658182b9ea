// A wall's pixel grid as physical points: pixel centres on the wall and room points projected to pixels, in double.
#pragma once

#include <cmath>

#include "cavern/display/Screen.h"
#include "cavern/math/Types.h"

namespace cavern::oracle {

// The wall's image grid, built only from its three corners (no engine projection code): pixel
// (0,0) is the top-left pixel, centres at +0.5, x along lowerLeft -> lowerRight, y downwards
// from upperLeft to lowerLeft.
struct WallPixels {
  Vec3d lowerLeft{0.0};  // metres, room frame
  Vec3d across{0.0};     // lowerRight - lowerLeft, metres
  Vec3d upwards{0.0};    // upperLeft - lowerLeft, metres
  Vec3d normal{0.0};     // unit, across x upwards: out of the image towards the viewer
  int width = 0;         // pixels
  int height = 0;        // pixels

  static WallPixels fromScreen(const Screen& s, int width, int height) {
    WallPixels w;
    w.lowerLeft = s.lowerLeft;
    w.across = s.lowerRight - s.lowerLeft;
    w.upwards = s.upperLeft - s.lowerLeft;
    w.normal = glm::normalize(glm::cross(w.across, w.upwards));
    w.width = width;
    w.height = height;
    return w;
  }

  // The physical point on the wall at pixel coordinates (px right, py down), room frame.
  Vec3d pointAt(double px, double py) const {
    return lowerLeft + (px / width) * across + (1.0 - py / height) * upwards;
  }
  // The physical centre of pixel (x, y): row 0 is the top row.
  Vec3d pixelCentre(int x, int y) const { return pointAt(x + 0.5, y + 0.5); }

  // Distance of a room point in front of the wall plane (positive on the viewer's side), metres.
  double heightAbove(const Vec3d& p) const { return glm::dot(p - lowerLeft, normal); }

  // Pixel coordinates (px right, py down) where the line from `eye` through `p` meets the wall
  // plane (the corners make a right angle, as Screen guarantees, so the two axes separate).
  // Needs the eye in front of the plane and p nearer the plane than the eye is (or beyond it):
  // heightAbove(eye) > heightAbove(p).
  Vec2d project(const Vec3d& eye, const Vec3d& p) const {
    const double eyeHeight = heightAbove(eye);
    const double s = eyeHeight / (eyeHeight - heightAbove(p));
    const Vec3d onWall = eye + s * (p - eye) - lowerLeft;
    const double a = glm::dot(onWall, across) / glm::dot(across, across);
    const double b = glm::dot(onWall, upwards) / glm::dot(upwards, upwards);
    return Vec2d(a * width, (1.0 - b) * height);
  }
};

}  // namespace cavern::oracle
