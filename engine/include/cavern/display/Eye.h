// Which eye a view is for.
#pragma once

#include <string_view>

namespace cavern {

enum class Eye { Left, Right, Mono };

constexpr std::string_view eyeName(Eye e) noexcept {
  return e == Eye::Left ? "left" : e == Eye::Right ? "right" : "mono";
}

}  // namespace cavern
