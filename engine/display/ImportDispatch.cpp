// Format names, detection by extension and content, and the dispatch from a file to its importer.
#include <cctype>

#include "ImportSupport.h"
#include "cavern/base/Json.h"
#include "cavern/display/DisplayImport.h"

namespace cavern {

namespace {

struct FormatName {
  SiteFormat format;
  std::string_view name;
};

constexpr FormatName NAMES[] = {
    {SiteFormat::Cavern, "cavern"},       {SiteFormat::ParaView, "paraview"},   {SiteFormat::VrJuggler, "vrjuggler"},
    {SiteFormat::Vrui, "vrui"},           {SiteFormat::Sgct, "sgct"},           {SiteFormat::OpenCover, "opencover"},
    {SiteFormat::MinVr, "minvr"},         {SiteFormat::Equalizer, "equalizer"},
};

constexpr FormatName ALIASES[] = {
    {SiteFormat::ParaView, "pvx"},        {SiteFormat::VrJuggler, "jconf"},     {SiteFormat::VrJuggler, "vr-juggler"},
    {SiteFormat::VrJuggler, "vrj"},       {SiteFormat::Vrui, "cfg"},            {SiteFormat::OpenCover, "covise"},
    {SiteFormat::OpenCover, "cover"},     {SiteFormat::Equalizer, "eqc"},       {SiteFormat::Equalizer, "eq"},
    {SiteFormat::Cavern, "json"},
};

// The name of the root element of an XML text (after prolog, comments, doctype), or "".
std::string xmlRootName(const std::string& t) {
  size_t p = 0;
  while (p < t.size()) {
    p = t.find('<', p);
    if (p == std::string::npos) return "";
    if (t.compare(p, 4, "<!--") == 0) {
      p = t.find("-->", p);
      if (p == std::string::npos) return "";
      continue;
    }
    if (t.compare(p, 2, "<?") == 0 || t.compare(p, 2, "<!") == 0) {
      p = t.find('>', p);
      if (p == std::string::npos) return "";
      continue;
    }
    std::string n;
    for (size_t q = p + 1; q < t.size() && (std::isalnum(static_cast<unsigned char>(t[q])) || t[q] == '_' || t[q] == ':' ||
                                             t[q] == '-' || t[q] == '.');
         ++q)
      n += t[q];
    return n;
  }
  return "";
}

std::optional<SiteFormat> detectJson(const std::string& text, const std::string& file) {
  try {
    const JsonValue v = parseJson(text, file);
    if (!v.isObject()) return std::nullopt;
    if (v.find("cavern_display")) return SiteFormat::Cavern;
    if (v.find("nodes") || v.find("masteraddress")) return SiteFormat::Sgct;
    return std::nullopt;
  } catch (const InputError&) {
    // Malformed: tell by the keys it mentions; the reader then reports the syntax error.
    if (text.find("\"cavern_display\"") != std::string::npos) return SiteFormat::Cavern;
    if (text.find("\"nodes\"") != std::string::npos || text.find("\"masteraddress\"") != std::string::npos)
      return SiteFormat::Sgct;
    return std::nullopt;
  }
}

std::optional<SiteFormat> detectXml(const std::string& text) {
  const std::string root = import::lower(xmlRootName(text));
  if (root == "coconfig") return SiteFormat::OpenCover;
  if (root == "minvr") return SiteFormat::MinVr;
  if (root == "pvx") return SiteFormat::ParaView;
  if (root == "configuration" || root.ends_with(":configuration")) return SiteFormat::VrJuggler;
  return std::nullopt;
}

std::string formatList() {
  std::string s;
  for (const FormatName& n : NAMES) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

}  // namespace

std::string siteFormatName(SiteFormat f) {
  for (const FormatName& n : NAMES)
    if (n.format == f) return std::string(n.name);
  return "unknown";
}

std::optional<SiteFormat> parseSiteFormat(std::string_view name) {
  const std::string t = import::lower(import::trim(name));
  for (const FormatName& n : NAMES)
    if (t == n.name) return n.format;
  for (const FormatName& n : ALIASES)
    if (t == n.name) return n.format;
  return std::nullopt;
}

std::optional<SiteFormat> detectSiteFormat(const std::filesystem::path& file, const std::string& text) {
  const std::string ext = import::lower(file.extension().string());
  if (ext == ".pvx") return SiteFormat::ParaView;
  if (ext == ".jconf") return SiteFormat::VrJuggler;
  if (ext == ".cfg") return SiteFormat::Vrui;
  if (ext == ".minvr") return SiteFormat::MinVr;
  if (ext == ".eqc") return SiteFormat::Equalizer;
  if (ext == ".json") return detectJson(text, file.string());
  if (ext == ".xml") return detectXml(text);
  // Unknown extension: by content.
  size_t p = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
  if (p >= text.size()) return std::nullopt;
  if (text[p] == '{') return detectJson(text, file.string());
  if (text[p] == '<') return detectXml(text);
  if (text.compare(p, 10, "#Equalizer") == 0) return SiteFormat::Equalizer;
  // The first word outside comments: "section" = Vrui, "server" / "global" = Equalizer.
  size_t q = p;
  while (q < text.size()) {
    if (text[q] == '#') {
      q = text.find('\n', q);
      if (q == std::string::npos) return std::nullopt;
    } else if (std::isspace(static_cast<unsigned char>(text[q]))) {
      ++q;
    } else {
      break;
    }
  }
  std::string word;
  while (q < text.size() && (std::isalnum(static_cast<unsigned char>(text[q])) || text[q] == '_')) word += text[q++];
  if (word == "section") return SiteFormat::Vrui;
  if (word == "server" || word == "global") return SiteFormat::Equalizer;
  return std::nullopt;
}

DisplayConfig importDisplayConfigText(const std::string& text, const std::filesystem::path& path,
                                      const ImportOptions& opts) {
  const std::string file = path.string();
  std::optional<SiteFormat> format = opts.format ? opts.format : detectSiteFormat(path, text);
  if (!format) {
    std::string hint;
    if (import::lower(xmlRootName(text)) == "cluster")
      hint = " It looks like an SGCT XML configuration (<Cluster>), SGCT's old format: convert it to SGCT JSON "
             "(SGCT 3 ships a converter) and import that.";
    throw InputError(file, 0, "", "cannot tell which display-configuration format this is (by extension or content)." +
                                      hint + " Pass --format with one of: " + formatList());
  }
  import::RawDisplay raw;
  switch (*format) {
    case SiteFormat::Cavern: {
      LoadOptions lo;
      lo.cornerToleranceMm = opts.cornerToleranceMm;
      DisplayConfig cfg = parseDisplayConfig(text, file, lo);
      if (opts.units)
        cfg.notes.push_back("--units ignored: a cavern display config declares its own \"units\"");
      return cfg;
    }
    case SiteFormat::ParaView: raw = import::readParaView(text, file, opts); break;
    case SiteFormat::VrJuggler: raw = import::readVrJuggler(text, file, opts); break;
    case SiteFormat::Vrui: raw = import::readVrui(text, file, opts); break;
    case SiteFormat::Sgct: raw = import::readSgct(text, file, opts); break;
    case SiteFormat::OpenCover: raw = import::readOpenCover(text, file, opts); break;
    case SiteFormat::MinVr: raw = import::readMinVr(text, file, opts); break;
    case SiteFormat::Equalizer: raw = import::readEqualizer(text, file, opts); break;
  }
  return import::finishImport(std::move(raw), *format, file, opts);
}

DisplayConfig importDisplayConfig(const std::filesystem::path& file, const ImportOptions& opts) {
  return importDisplayConfigText(import::readTextFile(file), file, opts);
}

DisplayConfig loadAnyDisplayConfig(const std::filesystem::path& file, const ImportOptions& opts) {
  const std::string text = import::readTextFile(file);
  const std::optional<SiteFormat> format = opts.format ? opts.format : detectSiteFormat(file, text);
  if (format == SiteFormat::Cavern) {
    LoadOptions lo;
    lo.cornerToleranceMm = opts.cornerToleranceMm;
    return loadDisplayConfig(file, lo);
  }
  return importDisplayConfigText(text, file, opts);
}

}  // namespace cavern
