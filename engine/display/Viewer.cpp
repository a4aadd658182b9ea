// Eye models: IPD rescaling along the eyes' own axis.
#include "cavern/display/Viewer.h"

namespace cavern {

EyeModel EyeModel::withIpd(double newIpd) const noexcept {
  EyeModel e = *this;
  const Vec3d mid = monoEyeInHead();
  Vec3d axis = rightEyeInHead - leftEyeInHead;
  const double len = glm::length(axis);
  axis = len > 0 ? axis / len : Vec3d(1, 0, 0);
  e.leftEyeInHead = mid - 0.5 * newIpd * axis;
  e.rightEyeInHead = mid + 0.5 * newIpd * axis;
  return e;
}

double EyeModel::ipd() const noexcept { return glm::length(rightEyeInHead - leftEyeInHead); }

}  // namespace cavern
