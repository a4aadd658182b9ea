// Reads the display config's "cluster" section (which rank or host renders which wall).
#include "cavern/display/ClusterConfig.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "ConfigText.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {
namespace {

const std::vector<std::string_view> CLUSTER_FIELDS = {"nodes", "barrier_timeout_s"};
const std::vector<std::string_view> NODE_FIELDS = {"rank", "host", "walls"};

std::string field(const std::string& path, std::string_view key) { return path + "/" + std::string(key); }

}  // namespace

ClusterConfig readClusterSection(const JsonValue& section, const ConfigSectionContext& where,
                                 const std::vector<std::string>& wallNames) {
  const std::string& file = where.file;
  if (!section.isObject())
    throw InputError(file, section.line, where.path, "expected an object {\"nodes\": [...]}, found " +
                                                         std::string(jsonTypeName(section.type)));
  config::checkFields(section, file, where.path, CLUSTER_FIELDS, "\"cluster\"");
  ClusterConfig c;
  c.given = true;
  if (const JsonValue* t = section.find("barrier_timeout_s")) {
    if (!t->isNumber() || !(t->number > 0) || !std::isfinite(t->number))
      throw InputError(file, t->line, field(where.path, "barrier_timeout_s"),
                       "expected a number of seconds > 0 (e.g. 10), found " + (t->isNumber() ? t->text : std::string(jsonTypeName(t->type))));
    c.barrierTimeoutS = t->number;
  }
  std::set<std::string> named;
  if (const JsonValue* nodes = section.find("nodes")) {
    const std::string np = field(where.path, "nodes");
    if (!nodes->isArray()) throw InputError(file, nodes->line, np, "expected an array of {\"rank\" or \"host\", \"walls\"}");
    for (std::size_t i = 0; i < nodes->items.size(); ++i) {
      const JsonValue& n = nodes->items[i];
      const std::string ip = np + "/" + std::to_string(i);
      if (!n.isObject()) throw InputError(file, n.line, ip, "expected an object {\"rank\": 0, \"walls\": [\"front\"]}");
      config::checkFields(n, file, ip, NODE_FIELDS, "a cluster node");
      ClusterNodeConfig node;
      node.line = n.line;
      const JsonValue* rank = n.find("rank");
      const JsonValue* host = n.find("host");
      if ((rank != nullptr) == (host != nullptr))
        throw InputError(file, n.line, ip, "give exactly one of \"rank\" (an MPI rank, 0, 1, ...) or \"host\" (a node's name)");
      if (rank) {
        if (!rank->isNumber() || rank->number < 0 || rank->number != std::floor(rank->number) || rank->number > 1e6)
          throw InputError(file, rank->line, field(ip, "rank"), "expected a whole number >= 0, found " + rank->text);
        node.rank = static_cast<int>(rank->number);
      } else {
        if (!host->isString() || host->text.empty())
          throw InputError(file, host->line, field(ip, "host"), "expected a non-empty host name string");
        node.host = host->text;
      }
      const JsonValue* walls = n.find("walls");
      if (!walls || !walls->isArray() || walls->items.empty())
        throw InputError(file, walls ? walls->line : n.line, field(ip, "walls"),
                         "expected a non-empty array of wall names, e.g. [\"front\"]");
      for (std::size_t k = 0; k < walls->items.size(); ++k) {
        const JsonValue& w = walls->items[k];
        const std::string wp = field(ip, "walls") + "/" + std::to_string(k);
        if (!w.isString()) throw InputError(file, w.line, wp, "expected a wall name string");
        if (std::find(wallNames.begin(), wallNames.end(), w.text) == wallNames.end()) {
          std::vector<std::string_view> names(wallNames.begin(), wallNames.end());
          std::string problem = "no wall is named \"" + w.text + "\"; the walls are " + config::quotedList(names);
          if (auto near = config::nearestName(w.text, names)) problem += "; did you mean \"" + *near + "\"?";
          throw InputError(file, w.line, wp, problem);
        }
        if (!named.insert(w.text).second)
          throw InputError(file, w.line, wp, "wall \"" + w.text + "\" is assigned twice; give each wall to one node");
        node.walls.push_back(w.text);
      }
      c.nodes.push_back(std::move(node));
    }
  }
  return c;
}

}  // namespace cavern
