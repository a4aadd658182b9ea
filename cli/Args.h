// A small command-line argument reader shared by the cavern subcommands.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cavern/math/Pose.h"

namespace cavern::cli {

// Parses "--name value" and "--flag" options. Unknown options are an error naming the option.
class Args {
public:
  // valueOptions take a value; flagOptions do not.
  Args(std::vector<std::string> argv, const std::vector<std::string>& valueOptions,
       const std::vector<std::string>& flagOptions, const std::string& command);

  bool has(const std::string& name) const { return mValues.count(name) || mFlags.count(name); }
  std::optional<std::string> value(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  long integer(const std::string& name, long fallback) const;
  bool flag(const std::string& name) const { return mFlags.count(name) > 0; }
  const std::vector<std::string>& positional() const { return mPositional; }

private:
  std::string mCommand;
  std::map<std::string, std::string> mValues;
  std::map<std::string, bool> mFlags;
  std::vector<std::string> mPositional;
};

// Parses "px py pz qw qx qy qz" (metres; quaternion normalized, must be finite and non-zero).
Pose parseHeadPose(const std::string& text);

}  // namespace cavern::cli
