// Writes a view's eye and clip-from-room matrix as hexadecimal floats (bit-exact text).
#include "cavern/cluster/ViewManifest.h"

#include <cstdio>

namespace cavern {

std::string viewManifest(const ViewSpec& v) {
  std::string s;
  char b[64];
  auto add = [&](const char* name, const double* values, int n) {
    s += name;
    for (int i = 0; i < n; ++i) {
      std::snprintf(b, sizeof b, " %a", values[i]);
      s += b;
    }
    s += "\n";
  };
  const double eye[3] = {v.eyeInRoom.x, v.eyeInRoom.y, v.eyeInRoom.z};
  add("eye_in_room", eye, 3);
  const Mat4d m = v.clipFromRoom();
  double cells[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) cells[4 * c + r] = m[c][r];
  add("clip_from_room_column_major", cells, 16);
  return s;
}

}  // namespace cavern
