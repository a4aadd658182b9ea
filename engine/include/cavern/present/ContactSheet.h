// Composes every wall and eye of one frame into one labelled image.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cavern/present/ImageWriter.h"

namespace cavern {

struct ContactSheetTile {
  const raster::Target* target = nullptr;
  std::string label;  // drawn under the tile
};

// Tiles in rows of `columns`, each scaled to fit `tileWidth` pixels wide (aspect kept), with
// its label drawn beneath; `title` across the top.
Rgb8Image makeContactSheet(const std::vector<ContactSheetTile>& tiles, int columns, int tileWidth,
                           const std::string& title);

}  // namespace cavern
