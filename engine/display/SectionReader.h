// The start every optional display-config section reader shares: where the section is, and failing with file, line and field on a wrong type or an unknown field.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ConfigText.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"
#include "cavern/display/ConfigSection.h"

namespace cavern::config {

class SectionReader {
protected:
  explicit SectionReader(const ConfigSectionContext& where) : mWhere(where) {}

  std::string at(std::string_view key) const { return jsonPointer(mWhere.path, key); }

  [[noreturn]] void fail(int line, const std::string& path, const std::string& problem) const {
    throw InputError(mWhere.file, line, path, problem);
  }

  static std::string typeOf(const JsonValue& v) { return std::string(jsonTypeName(v.type)); }

  void expectObject(const JsonValue& v, const std::string& path, const std::string& what) const {
    if (!v.isObject()) fail(v.line, path, "expected an object {...} (" + what + "), found " + typeOf(v));
  }

  void checkFields(const JsonValue& obj, const std::string& path, const std::vector<std::string_view>& allowed,
                   const std::string& what) const {
    config::checkFields(obj, mWhere.file, path, allowed, what);
  }

  const ConfigSectionContext& mWhere;
};

}  // namespace cavern::config
