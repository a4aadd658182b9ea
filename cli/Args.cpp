// Command-line parsing for the cavern subcommands.
#include "Args.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"

namespace cavern::cli {

Args::Args(std::vector<std::string> argv, const std::vector<std::string>& valueOptions,
           const std::vector<std::string>& flagOptions, const std::string& command)
    : mCommand(command) {
  auto isIn = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2), inlineValue;
      bool hasInline = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
        hasInline = true;
      }
      if (isIn(flagOptions, name)) {
        if (hasInline) throw Error("cavern " + command + ": --" + name + " takes no value");
        mFlags[name] = true;
      } else if (isIn(valueOptions, name)) {
        if (hasInline) {
          mValues[name] = inlineValue;
        } else {
          if (i + 1 >= argv.size())
            throw Error("cavern " + command + ": --" + name + " needs a value (see cavern " + command + " --help)");
          mValues[name] = argv[++i];
        }
      } else {
        throw Error("cavern " + command + ": unknown option --" + name + " (see cavern " + command + " --help)");
      }
    } else {
      mPositional.push_back(a);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = mValues.find(name);
  if (it == mValues.end()) return std::nullopt;
  return it->second;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) const {
  auto v = value(name);
  return v ? *v : fallback;
}

double Args::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    size_t used = 0;
    double d = std::stod(*v, &used);
    if (used != v->size() || !std::isfinite(d)) throw std::invalid_argument("x");
    return d;
  } catch (const std::exception&) {
    throw Error("cavern " + mCommand + ": --" + name + " expects a finite number, got '" + *v + "'");
  }
}

long Args::integer(const std::string& name, long fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    size_t used = 0;
    long n = std::stol(*v, &used);
    if (used != v->size()) throw std::invalid_argument("x");
    return n;
  } catch (const std::exception&) {
    throw Error("cavern " + mCommand + ": --" + name + " expects an integer, got '" + *v + "'");
  }
}

Pose parseHeadPose(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    try {
      size_t used = 0;
      double d = std::stod(tok, &used);
      if (used != tok.size()) throw std::invalid_argument("x");
      v.push_back(d);
    } catch (const std::exception&) {
      throw Error("--head: '" + tok + "' is not a number; expected \"px py pz qw qx qy qz\" (metres, unit quaternion w x y z)");
    }
  }
  if (v.size() != 7)
    throw Error("--head: expected 7 numbers \"px py pz qw qx qy qz\", got " + std::to_string(v.size()));
  for (double d : v)
    if (!std::isfinite(d)) throw Error("--head: every value must be finite (got NaN or Inf)");
  auto q = normalizedRotation(quatFromWxyz(v[3], v[4], v[5], v[6]));
  if (!q) throw Error("--head: the quaternion (qw qx qy qz) is zero; the identity is \"1 0 0 0\"");
  return Pose{Vec3d(v[0], v[1], v[2]), *q};
}

}  // namespace cavern::cli
