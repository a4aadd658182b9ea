// Where an optional display-config section came from, so its reader can name file, line and field.
#pragma once

#include <string>

namespace cavern {

struct JsonValue;

// Handed to each section reader (outputs, tracking, lens). Lengths in the section are in the
// file's declared unit: convert them once, at load, with config::findLengthUnit(units)->toMetres
// (engine/display/ConfigText.h: correctly rounded for cm and mm). Errors are thrown as
// InputError(file, value.line, path + "/field", "what is wrong; what would be right").
struct ConfigSectionContext {
  std::string file;         // the config file's name, as in messages
  std::string path;         // JSON pointer of the section, e.g. "/outputs" or "/walls/2/lens"
  std::string units = "m";  // the file's declared length unit: "m", "cm", "mm", "in" or "ft"
};

}  // namespace cavern
