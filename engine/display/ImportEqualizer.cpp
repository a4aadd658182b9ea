// Equalizer .eqc importer: wall { bottom_left bottom_right top_left } of canvas segments or compounds.
//
// Format (Equalizer's ASCII loader, "#Equalizer 1.x ascii"): nested "keyword { ... }" blocks,
// "keyword value" (number, "string" or an upper-case word such as ON), "keyword [ list ]" and '#'
// comments. Walls are read from canvas segments ("canvas { wall {..} segment { channel "c"
// viewport [x y w h] wall {..} } }"; a segment without its own wall takes the canvas wall's part
// given by its viewport, as Equalizer's Wall::apply does) or, when no canvas has walls, from
// compounds ("compound { channel "c" wall {..} }"). A wall is bottom_left, bottom_right, top_left
// [x y z]; "type HMD" makes it head-attached. "projection { }" walls are not imported (an error
// says so). Eye separation: observer eye_base, or eye_left / eye_right, or the global
// EQ_CONFIG_FATTR_EYE_BASE. Pixels: the channel's viewport (pixels, or fractions of its window's
// pixel viewport). Equalizer's frame is OpenGL's: right-handed, y up; lengths are metres by its
// convention (the default wall is 1.6 x 1.0 at 1 m, the default eye base 0.05), noted.
#include <cctype>
#include <cmath>
#include <functional>
#include <map>

#include "ImportSupport.h"

namespace cavern::import {

namespace {

enum class Tok { Ident, String, Number, LBrace, RBrace, LBracket, RBracket, End };

struct Token {
  Tok type = Tok::End;
  std::string text;
  int line = 0;
};

struct EqNode {
  std::string key;
  int line = 0;
  std::string path;
  bool block = false;                 // key { ... }
  std::vector<Token> values;          // scalar or list items
  bool list = false;                  // key [ ... ]
  std::vector<EqNode> children;

  const EqNode* child(std::string_view k) const {
    for (const EqNode& c : children)
      if (c.key == k) return &c;
    return nullptr;
  }
  std::string str() const { return values.empty() ? std::string() : values.front().text; }
};

class Lexer {
public:
  Lexer(const std::string& t, const std::string& f) : mText(t), mFile(f) {}

  Token next() {
    skip();
    Token t;
    t.line = mLine;
    if (mPos >= mText.size()) return t;
    const char c = mText[mPos];
    if (c == '{') { ++mPos; t.type = Tok::LBrace; t.text = "{"; return t; }
    if (c == '}') { ++mPos; t.type = Tok::RBrace; t.text = "}"; return t; }
    if (c == '[') { ++mPos; t.type = Tok::LBracket; t.text = "["; return t; }
    if (c == ']') { ++mPos; t.type = Tok::RBracket; t.text = "]"; return t; }
    if (c == '"') {
      ++mPos;
      t.type = Tok::String;
      while (true) {
        if (mPos >= mText.size()) throw InputError(mFile, t.line, "", "a string opened with '\"' on line " + std::to_string(t.line) + " is never closed");
        const char d = mText[mPos++];
        if (d == '"') break;
        if (d == '\n') ++mLine;
        if (d == '\\' && mPos < mText.size()) {
          t.text += mText[mPos++];
          continue;
        }
        t.text += d;
      }
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
      t.type = Tok::Number;
      while (mPos < mText.size() && !std::isspace(static_cast<unsigned char>(mText[mPos])) &&
             std::string_view("{}[]\"#").find(mText[mPos]) == std::string_view::npos)
        t.text += mText[mPos++];
      return t;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      t.type = Tok::Ident;
      while (mPos < mText.size() && (std::isalnum(static_cast<unsigned char>(mText[mPos])) || mText[mPos] == '_'))
        t.text += mText[mPos++];
      return t;
    }
    throw InputError(mFile, mLine, "", std::string("unexpected character '") + c + "'");
  }

private:
  void skip() {
    while (mPos < mText.size()) {
      const char c = mText[mPos];
      if (c == '\n') {
        ++mLine;
        ++mPos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++mPos;
      } else if (c == '#') {
        while (mPos < mText.size() && mText[mPos] != '\n') ++mPos;
      } else {
        break;
      }
    }
  }
  const std::string& mText;
  const std::string& mFile;
  size_t mPos = 0;
  int mLine = 1;
};

bool isWord(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

class Parser {
public:
  Parser(const std::string& text, const std::string& file) : mLex(text, file), mFile(file) { mTok = mLex.next(); }

  EqNode parse() {
    EqNode top;
    top.path = "";
    items(top, true);
    return top;
  }

private:
  void advance() { mTok = mLex.next(); }

  void items(EqNode& parent, bool topLevel) {
    while (true) {
      if (mTok.type == Tok::End) {
        if (!topLevel)
          throw InputError(mFile, parent.line, parent.path, "the block '" + parent.key + " {' opened on line " +
                                                                std::to_string(parent.line) + " is never closed with '}'");
        return;
      }
      if (mTok.type == Tok::RBrace) {
        if (topLevel) throw InputError(mFile, mTok.line, "", "a '}' without a matching '{'");
        advance();
        return;
      }
      if (mTok.type != Tok::Ident)
        throw InputError(mFile, mTok.line, parent.path, "expected a keyword, found '" + mTok.text + "'");
      EqNode n;
      n.key = mTok.text;
      n.line = mTok.line;
      n.path = parent.path + "/" + n.key;
      advance();
      if (mTok.type == Tok::LBrace) {
        n.block = true;
        advance();
        items(n, false);
      } else if (mTok.type == Tok::LBracket) {
        n.list = true;
        advance();
        while (mTok.type != Tok::RBracket) {
          if (mTok.type == Tok::End)
            throw InputError(mFile, n.line, n.path, "the list '" + n.key + " [' opened on line " + std::to_string(n.line) +
                                                        " is never closed with ']'");
          if (mTok.type == Tok::LBrace || mTok.type == Tok::RBrace || mTok.type == Tok::LBracket)
            throw InputError(mFile, mTok.line, n.path, "unexpected '" + mTok.text + "' inside the list of " + n.key);
          n.values.push_back(mTok);
          advance();
        }
        advance();
      } else if (mTok.type == Tok::String || mTok.type == Tok::Number || (mTok.type == Tok::Ident && isWord(mTok.text)) ||
                 (mTok.type == Tok::Ident && (n.key == "type" || n.key == "focus_mode"))) {
        // A lower-case word is the next keyword, except after "type" (fixed, HMD, ...) and "focus_mode".

        n.values.push_back(mTok);
        advance();
      }
      parent.children.push_back(std::move(n));
    }
  }

  Lexer mLex;
  const std::string& mFile;
  Token mTok;
};

Vec3d listVec3(const EqNode& n, const std::string& file) {
  if (!n.list || n.values.size() != 3)
    throw InputError(file, n.line, n.path, n.key + " must be a list of three numbers, like " + n.key + " [ -1.5 -1 -1.5 ]");
  Vec3d v;
  for (int i = 0; i < 3; ++i) {
    if (n.values[i].type != Tok::Number)
      throw InputError(file, n.values[i].line, n.path, n.key + ": '" + n.values[i].text + "' is not a number");
    v[i] = parseNumber(n.values[i].text, file, n.values[i].line, n.path, n.key);
  }
  return v;
}

std::vector<double> listNumbers(const EqNode& n, const std::string& file) {
  std::vector<double> out;
  for (const Token& t : n.values) out.push_back(parseNumber(t.text, file, t.line, n.path, n.key));
  return out;
}

double scalar(const EqNode& n, const std::string& file) {
  if (n.values.size() != 1) throw InputError(file, n.line, n.path, n.key + " needs one number");
  return parseNumber(n.values.front().text, file, n.values.front().line, n.path, n.key);
}

struct EqWall {
  Vec3d bl, br, tl;
  bool hmd = false;
  int line = 0;
  std::string path;
};

std::optional<EqWall> wallOf(const EqNode& holder, const std::string& file) {
  if (const EqNode* p = holder.child("projection"); p && !holder.child("wall"))
    throw InputError(file, p->line, p->path, "'projection { origin distance fov hpr }' walls are not imported; give "
                                             "the wall by its corners: wall { bottom_left [..] bottom_right [..] top_left [..] }");
  const EqNode* w = holder.child("wall");
  if (!w) return std::nullopt;
  EqWall out;
  out.line = w->line;
  out.path = w->path;
  const char* names[] = {"bottom_left", "bottom_right", "top_left"};
  Vec3d* dst[] = {&out.bl, &out.br, &out.tl};
  for (int i = 0; i < 3; ++i) {
    const EqNode* c = w->child(names[i]);
    if (!c)
      throw InputError(file, w->line, w->path, std::string("the wall has no ") + names[i] +
                                                   "; a wall needs bottom_left, bottom_right and top_left [x y z]");
    *dst[i] = listVec3(*c, file);
  }
  if (const EqNode* t = w->child("type")) {
    const std::string ty = t->str();
    if (ty == "HMD") out.hmd = true;
    else if (ty != "fixed")
      throw InputError(file, t->line, t->path, "wall type '" + ty + "' is not fixed or HMD");
  }
  return out;
}

// Equalizer's Wall::apply: the part [x y w h] (fractions) of a wall.
EqWall applyViewport(const EqWall& w, const std::vector<double>& vp) {
  const Vec3d u = w.br - w.bl, v = w.tl - w.bl;
  EqWall out = w;
  out.bl = w.bl + u * vp[0] + v * vp[1];
  out.br = out.bl + u * vp[2];
  out.tl = out.bl + v * vp[3];
  return out;
}

}  // namespace

RawDisplay readEqualizer(const std::string& text, const std::string& file, const ImportOptions&) {
  const EqNode top = Parser(text, file).parse();
  RawDisplay raw;
  raw.unit = standardUnit("m", "Equalizer's convention: metres (its default wall is 1.6 x 1.0 at 1 m)", true);
  raw.up = UpAxis::PosY;
  raw.upHow = "Equalizer's OpenGL frame, y up";

  // Index channels by name: their viewport and their window's viewport.
  struct ChannelInfo {
    std::vector<double> viewport, windowViewport;
  };
  std::map<std::string, ChannelInfo> channels;
  std::vector<const EqNode*> canvases, compoundsWithWalls, observers, eyeLists;
  std::optional<double> globalEyeBase;
  bool hintStereo = false;
  std::function<void(const EqNode&, const EqNode*)> scan = [&](const EqNode& n, const EqNode* window) {
    for (const EqNode& c : n.children) {
      if (c.key == "window" && c.block) {
        scan(c, &c);
        continue;
      }
      if (c.key == "channel" && c.block) {
        if (const EqNode* nm = c.child("name")) {
          ChannelInfo ci;
          if (const EqNode* vp = c.child("viewport")) ci.viewport = listNumbers(*vp, file);
          if (window)
            if (const EqNode* wvp = window->child("viewport")) ci.windowViewport = listNumbers(*wvp, file);
          channels[nm->str()] = ci;
        }
      }
      if (c.key == "canvas" && c.block) canvases.push_back(&c);
      if (c.key == "compound" && c.block && (c.child("wall") || c.child("projection"))) compoundsWithWalls.push_back(&c);
      if (c.key == "observer" && c.block) observers.push_back(&c);
      if (c.key == "eye" && c.list) eyeLists.push_back(&c);
      if (c.key == "EQ_CONFIG_FATTR_EYE_BASE") globalEyeBase = scalar(c, file);
      if ((c.key == "hint_stereo" || c.key == "EQ_WINDOW_IATTR_HINT_STEREO") && c.str() == "ON") hintStereo = true;
      if (c.block) scan(c, window);
    }
  };
  scan(top, nullptr);

  // Eye separation.
  for (const EqNode* o : observers) {
    if (const EqNode* eb = o->child("eye_base")) {
      raw.ipd = scalar(*eb, file);
      raw.ipdHow = "observer eye_base";
      break;
    }
    const EqNode* el = o->child("eye_left");
    const EqNode* er = o->child("eye_right");
    if (el && er) {
      raw.ipd = glm::length(listVec3(*er, file) - listVec3(*el, file));
      raw.ipdHow = "observer eye_right - eye_left";
      break;
    }
  }
  if (!raw.ipd && globalEyeBase) {
    raw.ipd = *globalEyeBase;
    raw.ipdHow = "EQ_CONFIG_FATTR_EYE_BASE";
  }
  if (!raw.ipd) {
    raw.ipd = 0.05;
    raw.ipdHow = "Equalizer's default eye base";
    raw.notes.push_back("no eye_base: Equalizer's default 0.05 used");
  }

  // Stereo: the eyes the compounds render.
  bool sawLR = false, sawCyclop = false;
  for (const EqNode* e : eyeLists)
    for (const Token& t : e->values) {
      if (t.text == "LEFT" || t.text == "RIGHT") sawLR = true;
      if (t.text == "CYCLOP") sawCyclop = true;
    }
  if (sawLR || hintStereo) raw.stereo = true;
  else if (sawCyclop) raw.stereo = false;

  auto pixelsFor = [&](const EqNode& holder, RawWall& w) {
    const EqNode* ch = holder.child("channel");
    if (!ch || ch->values.empty()) return;
    auto it = channels.find(ch->str());
    if (it == channels.end()) return;
    const ChannelInfo& ci = it->second;
    const std::vector<double>& cv = ci.viewport;
    const std::vector<double>& wv = ci.windowViewport;
    const bool windowPixels = wv.size() == 4 && (wv[2] > 1 || wv[3] > 1);
    if (cv.size() == 4 && (cv[2] > 1 || cv[3] > 1)) {
      w.pixelWidth = static_cast<int>(std::lround(cv[2]));
      w.pixelHeight = static_cast<int>(std::lround(cv[3]));
    } else if (cv.size() == 4 && windowPixels) {
      w.pixelWidth = std::max(1, static_cast<int>(std::lround(cv[2] * wv[2])));
      w.pixelHeight = std::max(1, static_cast<int>(std::lround(cv[3] * wv[3])));
    } else if (cv.empty() && windowPixels) {
      w.pixelWidth = static_cast<int>(std::lround(wv[2]));
      w.pixelHeight = static_cast<int>(std::lround(wv[3]));
    }
  };
  auto nameOf = [&](const EqNode& holder, const std::string& fallback) {
    if (const EqNode* n = holder.child("name")) return n->str();
    if (const EqNode* ch = holder.child("channel"); ch && !ch->values.empty()) return ch->str();
    return fallback;
  };
  auto add = [&](const EqWall& ew, const std::string& name, const EqNode& holder) {
    RawWall w;
    w.name = name;
    w.line = holder.line;
    w.path = holder.path;
    w.lowerLeft = ew.bl;
    w.lowerRight = ew.br;
    w.upperLeft = ew.tl;
    w.headAttached = ew.hmd;
    pixelsFor(holder, w);
    raw.walls.push_back(std::move(w));
  };

  int segmentIndex = 0;
  for (const EqNode* cv : canvases) {
    const std::optional<EqWall> canvasWall = wallOf(*cv, file);
    for (const EqNode& seg : cv->children) {
      if (seg.key != "segment" || !seg.block) continue;
      ++segmentIndex;
      std::optional<EqWall> w = wallOf(seg, file);
      if (!w && canvasWall) {
        std::vector<double> vp{0, 0, 1, 1};
        if (const EqNode* v = seg.child("viewport")) vp = listNumbers(*v, file);
        if (vp.size() != 4) throw InputError(file, seg.line, seg.path, "the segment viewport must be [ x y width height ]");
        w = applyViewport(*canvasWall, vp);
      }
      if (!w) {
        raw.notes.push_back("segment at " + file + ":" + std::to_string(seg.line) + " has no wall (nor has its canvas): skipped");
        continue;
      }
      add(*w, nameOf(seg, "segment" + std::to_string(segmentIndex)), seg);
    }
  }
  if (raw.walls.empty()) {
    int k = 0;
    for (const EqNode* c : compoundsWithWalls) {
      ++k;
      const std::optional<EqWall> w = wallOf(*c, file);
      if (w) add(*w, nameOf(*c, "compound" + std::to_string(k)), *c);
    }
  } else if (!compoundsWithWalls.empty()) {
    raw.notes.push_back("walls read from the canvases; the " + std::to_string(compoundsWithWalls.size()) +
                        " compound walls are not imported again");
  }
  if (raw.walls.empty())
    throw InputError(file, 1, "", "no canvas segment or compound has a wall { bottom_left bottom_right top_left }: nothing to render");
  return raw;
}

}  // namespace cavern::import
