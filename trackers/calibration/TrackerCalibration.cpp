// Tracker-to-room calibration: signed axis permutations (proper or mirrored) and the pose chain to roomFromHead.
#include "cavern/trackers/calibration/TrackerCalibration.h"

#include <cctype>
#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

namespace cavern {

bool AxisRemap::valid() const noexcept {
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    if (from[i] < 0 || from[i] > 2 || seen[from[i]] || (sign[i] != 1 && sign[i] != -1)) return false;
    seen[from[i]] = true;
  }
  return true;
}

Mat3d AxisRemap::matrix() const noexcept {
  Mat3d m(0.0);
  for (int i = 0; i < 3; ++i) m[from[i]][i] = sign[i];  // row i, column from[i]
  return m;
}

bool AxisRemap::mirrors() const noexcept { return glm::determinant(matrix()) < 0.0; }

Vec3d AxisRemap::apply(const Vec3d& v) const noexcept {
  return Vec3d(sign[0] * v[from[0]], sign[1] * v[from[1]], sign[2] * v[from[2]]);
}

Quatd AxisRemap::apply(const Quatd& q) const noexcept {
  // M R M^T = P R P^T with P = det(M) M proper (det(-M) = -det M in 3-D): conjugate by P's quaternion.
  Mat3d p = matrix();
  if (glm::determinant(p) < 0.0) p = -p;
  const Quatd qp = glm::normalize(glm::quat_cast(p));
  return glm::normalize(qp * q * glm::conjugate(qp));
}

std::optional<AxisRemap> AxisRemap::parse(std::string_view spec) noexcept {
  std::string s;
  for (char c : spec)
    if (c != ' ' && c != '\t') s += char(std::tolower(static_cast<unsigned char>(c)));
  if (s == "identity" || s == "y-up") return AxisRemap{};
  if (s == "z-up") return zUpToYUp();
  if (s == "left-y-up") return leftHandedYUp();
  if (s == "left-z-up") return leftHandedZUp();
  AxisRemap r;
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    int sg = 1;
    if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) sg = s[pos++] == '-' ? -1 : 1;
    if (pos >= s.size() || s[pos] < 'x' || s[pos] > 'z') return std::nullopt;
    r.from[i] = s[pos++] - 'x';
    r.sign[i] = sg;
    if (i < 2 && (pos >= s.size() || s[pos++] != ',')) return std::nullopt;
  }
  if (pos != s.size() || !r.valid()) return std::nullopt;
  return r;
}

std::string AxisRemap::name() const {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (i) s += ',';
    if (sign[i] < 0) s += '-';
    s += char('x' + from[i]);
  }
  return s;
}

Pose TrackerCalibration::roomFromSensor(const Pose& trackerFromSensor) const noexcept {
  const Pose remapped{axes.apply(unitScale * trackerFromSensor.position), axes.apply(trackerFromSensor.orientation)};
  return roomFromTracker * remapped;
}

Pose TrackerCalibration::roomFromHead(const Pose& trackerFromSensor) const noexcept {
  return roomFromSensor(trackerFromSensor) * sensorFromHead;
}

Vec3d TrackerCalibration::headAngularVelocity(const Vec3d& w) const noexcept {
  // An angular velocity is a pseudovector: under the change of basis M it becomes det(M) M w.
  const Vec3d remapped = (axes.mirrors() ? -1.0 : 1.0) * axes.apply(w);
  return glm::conjugate(sensorFromHead.orientation) * remapped;
}

}  // namespace cavern
