// Resource lookup relative to the executable, with embedded fallbacks.
#include "Resources.h"

#include <unistd.h>

#include <vector>

#include "Embedded.h"
#include "cavern/display/DisplayImport.h"

namespace cavern::cli {

namespace fs = std::filesystem;

static fs::path executableDir() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::current_path();
  return p.parent_path();
}

std::optional<fs::path> findResource(const std::string& relative) {
  const fs::path exe = executableDir();
  std::vector<fs::path> roots = {exe, exe / "..", exe / ".." / "..", exe / ".." / ".." / "..",
                                 exe / ".." / "share" / "cavern", fs::path(CAVERN_SOURCE_DIR)};
  for (const auto& r : roots) {
    std::error_code ec;
    fs::path candidate = r / relative;
    if (fs::is_regular_file(candidate, ec)) return fs::weakly_canonical(candidate, ec);
  }
  return std::nullopt;
}

DisplayConfig loadDisplayOrDefault(const std::optional<std::string>& file) {
  if (file) return loadAnyDisplayConfig(*file);  // cavern JSON or any supported site format
  if (auto p = findResource("display_configs/cave4.json")) return loadDisplayConfig(*p);
  return parseDisplayConfig(std::string(embeddedCave4Json()), "<embedded display_configs/cave4.json>");
}

}  // namespace cavern::cli
