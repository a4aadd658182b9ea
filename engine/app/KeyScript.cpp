// Parses scripted key input ("I:0-30,Tab:31") into per-frame held and pressed keys.
#include "cavern/app/KeyScript.h"

#include <sstream>
#include <vector>

#include "cavern/base/Error.h"

namespace cavern {
namespace {

struct NamedKey {
  const char* name;
  Key key;
};

constexpr NamedKey KEYS[] = {
    {"W", Key::W}, {"A", Key::A}, {"S", Key::S}, {"D", Key::D}, {"Q", Key::Q}, {"E", Key::E}, {"C", Key::C},
    {"Space", Key::Space}, {"Shift", Key::Shift}, {"Left", Key::Left}, {"Right", Key::Right}, {"Up", Key::Up},
    {"Down", Key::Down}, {"Tab", Key::Tab}, {"Escape", Key::Escape}, {"F1", Key::F1}, {"F2", Key::F2},
    {"F3", Key::F3}, {"F4", Key::F4}, {"F5", Key::F5}, {"O", Key::O}, {"P", Key::P}, {"I", Key::I}, {"K", Key::K},
    {"L", Key::L}, {"M", Key::M}, {"G", Key::G}, {"Minus", Key::Minus}, {"Plus", Key::Plus},
};

bool wholeNumber(const std::string& s, uint64_t& v) {
  if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  v = std::stoull(s);
  return true;
}

}  // namespace

Key keyByName(const std::string& name) noexcept {
  for (const NamedKey& k : KEYS)
    if (name == k.name) return k.key;
  return Key::Count;
}

std::function<PresentInput(uint64_t)> parseKeyScript(const std::string& script) {
  struct Span {
    Key key;
    uint64_t from, to;
  };
  std::vector<Span> spans;
  std::stringstream items(script);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    const auto colon = item.find(':');
    auto bad = [&](const std::string& why) {
      throw Error("key script \"" + script + "\": \"" + item + "\": " + why +
                  " (expected KEY:FROM-TO or KEY:FRAME, e.g. \"I:0-30,Tab:31\")");
    };
    if (colon == std::string::npos) bad("no ':' between the key and its frames");
    const Key key = keyByName(item.substr(0, colon));
    if (key == Key::Count) bad("unknown key \"" + item.substr(0, colon) + "\"");
    const std::string frames = item.substr(colon + 1);
    const auto dash = frames.find('-');
    Span s{key, 0, 0};
    if (!wholeNumber(frames.substr(0, dash), s.from)) bad("\"" + frames + "\" is not FRAME or FROM-TO");
    s.to = s.from;
    if (dash != std::string::npos && (!wholeNumber(frames.substr(dash + 1), s.to) || s.to < s.from))
      bad("\"" + frames + "\" is not FROM-TO with FROM <= TO");
    spans.push_back(s);
  }
  if (spans.empty()) throw Error("key script \"" + script + "\" holds no keys");
  return [spans](uint64_t frame) {
    PresentInput in;
    for (const Span& s : spans) {
      if (frame < s.from || frame > s.to) continue;
      in.held.push_back(s.key);
      if (frame == s.from) in.pressed.push_back(s.key);
    }
    return in;
  };
}

}  // namespace cavern
