// Splits walls into sub-screen tiles for sort-first rendering over several ranks.
#include "cavern/cluster/WallSplit.h"

#include <sstream>

#include "cavern/base/Error.h"

namespace cavern {
namespace {

int wallNamed(const DisplayConfig& d, const std::string& name) {
  for (std::size_t i = 0; i < d.walls.size(); ++i)
    if (d.walls[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::vector<WallSplitSpec> parseSplitOption(const std::string& spec, const DisplayConfig& d) {
  std::vector<WallSplitSpec> out;
  auto bad = [&](const std::string& why) {
    throw Error("--cluster-split \"" + spec + "\": " + why + " (expected WALL=COLUMNSxROWS[,...], e.g. \"front=2x1\")");
  };
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('='), x = item.find('x', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || x == std::string::npos) bad("\"" + item + "\" is not WALL=COLUMNSxROWS");
    WallSplitSpec s;
    s.wall = item.substr(0, eq);
    const int w = wallNamed(d, s.wall);
    if (w < 0) bad("no wall is named \"" + s.wall + "\" in " + d.file);
    for (const WallSplitSpec& o : out)
      if (o.wall == s.wall) bad("wall \"" + s.wall + "\" is split twice");
    const std::string cols = item.substr(eq + 1, x - eq - 1), rows = item.substr(x + 1);
    if (cols.empty() || rows.empty() || cols.size() > 4 || rows.size() > 4 ||
        cols.find_first_not_of("0123456789") != std::string::npos || rows.find_first_not_of("0123456789") != std::string::npos)
      bad("\"" + item + "\": columns and rows must be whole numbers");
    s.columns = std::stoi(cols);
    s.rows = std::stoi(rows);
    const WallConfig& wall = d.walls[static_cast<std::size_t>(w)];
    if (s.columns < 1 || s.rows < 1 || s.columns > wall.pixelWidth || s.rows > wall.pixelHeight)
      bad("wall \"" + s.wall + "\" (" + std::to_string(wall.pixelWidth) + "x" + std::to_string(wall.pixelHeight) +
          " pixels) cannot be split " + cols + "x" + rows);
    out.push_back(s);
  }
  if (out.empty()) bad("no split given");
  return out;
}

TiledDisplay splitWalls(const DisplayConfig& d, const std::vector<WallSplitSpec>& splits) {
  TiledDisplay t;
  t.tiled = d;
  t.tiled.walls.clear();
  t.tiled.outputs = OutputsConfig{};
  std::vector<std::vector<std::string>> tileNames(d.walls.size());
  for (std::size_t w = 0; w < d.walls.size(); ++w) {
    const WallConfig& wall = d.walls[w];
    const WallSplitSpec* s = nullptr;
    for (const WallSplitSpec& x : splits)
      if (x.wall == wall.name) s = &x;
    if (!s || (s->columns == 1 && s->rows == 1)) {
      t.tiled.walls.push_back(wall);
      t.tiles.push_back({static_cast<int>(w), 0, 0, wall.pixelWidth, wall.pixelHeight});
      tileNames[w].push_back(wall.name);
      continue;
    }
    if (wall.lens && wall.lens->given)
      throw Error("wall \"" + wall.name + "\" has a lens: its pre-warp needs the whole eye image, it cannot be split");
    t.split = true;
    const Vec3d across = wall.screen.lowerRight - wall.screen.lowerLeft, up = wall.screen.upperLeft - wall.screen.lowerLeft;
    for (int r = 0; r < s->rows; ++r)
      for (int c = 0; c < s->columns; ++c) {
        // Pixel rectangle (row 0 at the top), then its corners on the screen in double.
        const int x0 = wall.pixelWidth * c / s->columns, x1 = wall.pixelWidth * (c + 1) / s->columns;
        const int y0 = wall.pixelHeight * r / s->rows, y1 = wall.pixelHeight * (r + 1) / s->rows;
        const double u0 = double(x0) / wall.pixelWidth, u1 = double(x1) / wall.pixelWidth;
        const double v0 = double(wall.pixelHeight - y1) / wall.pixelHeight, v1 = double(wall.pixelHeight - y0) / wall.pixelHeight;
        WallConfig tile = wall;
        tile.name = wall.name + "#" + std::to_string(r * s->columns + c);
        tile.output = wall.output + "#" + std::to_string(r * s->columns + c);
        tile.pixelWidth = x1 - x0;
        tile.pixelHeight = y1 - y0;
        const Vec3d ll = wall.screen.lowerLeft + u0 * across + v0 * up;
        tile.screen = wall.screen;
        tile.screen.lowerLeft = ll;
        tile.screen.lowerRight = ll + (u1 - u0) * across;
        tile.screen.upperLeft = ll + (v1 - v0) * up;
        tile.screen.width = wall.screen.width * (u1 - u0);
        tile.screen.height = wall.screen.height * (v1 - v0);
        t.tiled.walls.push_back(tile);
        t.tiles.push_back({static_cast<int>(w), x0, y0, x1 - x0, y1 - y0});
        tileNames[w].push_back(tile.name);
      }
  }
  // Cluster entries that name a split wall name its tiles.
  for (ClusterNodeConfig& n : t.tiled.cluster.nodes) {
    std::vector<std::string> walls;
    for (const std::string& name : n.walls) {
      const int w = wallNamed(d, name);
      if (w < 0) walls.push_back(name);
      else walls.insert(walls.end(), tileNames[static_cast<std::size_t>(w)].begin(), tileNames[static_cast<std::size_t>(w)].end());
    }
    n.walls = std::move(walls);
  }
  return t;
}

}  // namespace cavern
