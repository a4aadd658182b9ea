// Reads the display config's "lens" section into its typed struct (placeholder: an empty object).
#include "cavern/display/LensConfig.h"

#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {

LensConfig readLensSection(const JsonValue& section, const ConfigSectionContext& where) {
  if (!section.isObject() || !section.members.empty())
    throw InputError(where.file, section.line, where.path,
                     "this version of cavern accepts only an empty object {} here");
  LensConfig c;
  c.given = true;
  return c;
}

}  // namespace cavern
