// Up-axis names and the rotations between up conventions.
#include "cavern/math/UpAxis.h"

#include <cctype>
#include <cmath>
#include <numbers>

#include "cavern/math/Quaternion.h"

namespace cavern {

std::optional<UpAxis> parseUpAxis(std::string_view s) noexcept {
  std::string t;
  for (char c : s) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "y" || t == "+y") return UpAxis::PosY;
  if (t == "z" || t == "+z") return UpAxis::PosZ;
  if (t == "x" || t == "+x") return UpAxis::PosX;
  if (t == "-y") return UpAxis::NegY;
  if (t == "-z") return UpAxis::NegZ;
  if (t == "-x") return UpAxis::NegX;
  return std::nullopt;
}

std::string upAxisName(UpAxis a) {
  switch (a) {
    case UpAxis::PosY: return "+y";
    case UpAxis::PosZ: return "+z";
    case UpAxis::NegY: return "-y";
    case UpAxis::NegZ: return "-z";
    case UpAxis::PosX: return "+x";
    case UpAxis::NegX: return "-x";
  }
  return "?";
}

Vec3d upVector(UpAxis a) noexcept {
  switch (a) {
    case UpAxis::PosY: return {0, 1, 0};
    case UpAxis::PosZ: return {0, 0, 1};
    case UpAxis::NegY: return {0, -1, 0};
    case UpAxis::NegZ: return {0, 0, -1};
    case UpAxis::PosX: return {1, 0, 0};
    case UpAxis::NegX: return {-1, 0, 0};
  }
  return {0, 1, 0};
}

Quatd rotationBetweenUpAxes(UpAxis from, UpAxis to) noexcept {
  const Vec3d a = upVector(from), b = upVector(to);
  const double c = glm::dot(a, b);
  if (c > 0.5) return Quatd(1, 0, 0, 0);
  Vec3d axis = glm::cross(a, b);
  if (c < -0.5) {
    // Opposite: half turn about a coordinate axis perpendicular to both.
    axis = (std::abs(a.x) < 0.5) ? Vec3d(1, 0, 0) : Vec3d(0, 0, 1);
    return quatFromAxisAngle(axis, std::numbers::pi);
  }
  return quatFromAxisAngle(glm::normalize(axis), 0.5 * std::numbers::pi);
}

}  // namespace cavern
