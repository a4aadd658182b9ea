// Format names, detection by extension and content, and loading any config (cavern's own JSON or a site format).
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayImport.h"

namespace cavern {
namespace {

const std::string ROOT = std::string(CAVERN_SOURCE_DIR) + "/";

TEST(ImportDispatch, FormatNamesRoundTripAndAliasesParse) {
  for (SiteFormat f : {SiteFormat::Cavern, SiteFormat::ParaView, SiteFormat::VrJuggler, SiteFormat::Vrui, SiteFormat::Sgct,
                       SiteFormat::OpenCover, SiteFormat::MinVr, SiteFormat::Equalizer})
    EXPECT_EQ(parseSiteFormat(siteFormatName(f)), f) << siteFormatName(f);
  EXPECT_EQ(parseSiteFormat("PVX"), SiteFormat::ParaView);
  EXPECT_EQ(parseSiteFormat("jconf"), SiteFormat::VrJuggler);
  EXPECT_EQ(parseSiteFormat("covise"), SiteFormat::OpenCover);
  EXPECT_EQ(parseSiteFormat("eqc"), SiteFormat::Equalizer);
  EXPECT_EQ(parseSiteFormat("unity"), std::nullopt);
}

TEST(ImportDispatch, DetectionByExtensionThenContent) {
  EXPECT_EQ(detectSiteFormat("a.pvx", ""), SiteFormat::ParaView);
  EXPECT_EQ(detectSiteFormat("a.JCONF", ""), SiteFormat::VrJuggler);
  EXPECT_EQ(detectSiteFormat("Vrui.cfg", ""), SiteFormat::Vrui);
  EXPECT_EQ(detectSiteFormat("a.minvr", ""), SiteFormat::MinVr);
  EXPECT_EQ(detectSiteFormat("a.eqc", ""), SiteFormat::Equalizer);
  // .json: cavern's own by its "cavern_display" key, SGCT by "nodes" / "masteraddress".
  EXPECT_EQ(detectSiteFormat("a.json", "{\"cavern_display\": 1, \"nodes\": []}"), SiteFormat::Cavern);
  EXPECT_EQ(detectSiteFormat("a.json", "{\"version\": 1, \"nodes\": []}"), SiteFormat::Sgct);
  EXPECT_EQ(detectSiteFormat("a.json", "{\"masteraddress\": \"x\""), SiteFormat::Sgct);  // even when malformed
  EXPECT_EQ(detectSiteFormat("a.json", "{\"something\": 1}"), std::nullopt);
  // .xml: by the root element.
  EXPECT_EQ(detectSiteFormat("a.xml", "<?xml version=\"1.0\"?>\n<!-- c -->\n<COCONFIG version=\"1\"/>"), SiteFormat::OpenCover);
  EXPECT_EQ(detectSiteFormat("a.xml", "<MinVR/>"), SiteFormat::MinVr);
  EXPECT_EQ(detectSiteFormat("a.xml", "<pvx/>"), SiteFormat::ParaView);
  EXPECT_EQ(detectSiteFormat("a.xml", "<?xml?><configuration xmlns=\"http://www.vrjuggler.org\"/>"), SiteFormat::VrJuggler);
  EXPECT_EQ(detectSiteFormat("a.xml", "<Cluster/>"), std::nullopt);
  // No extension: by content.
  EXPECT_EQ(detectSiteFormat("config", "#Equalizer 1.2 ascii\nserver {}"), SiteFormat::Equalizer);
  EXPECT_EQ(detectSiteFormat("config", "# comment\nsection Vrui\nendsection\n"), SiteFormat::Vrui);
  EXPECT_EQ(detectSiteFormat("config", "  <COCONFIG/>"), SiteFormat::OpenCover);
  EXPECT_EQ(detectSiteFormat("config", "{\"cavern_display\": 1}"), SiteFormat::Cavern);
  EXPECT_EQ(detectSiteFormat("config", "hello"), std::nullopt);
}

TEST(ImportDispatch, AnUnknownFormatSaysWhatToPass) {
  try {
    importDisplayConfigText("<Cluster masterAddress=\"localhost\"/>", "old.xml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--format"), std::string::npos) << m;
    EXPECT_NE(m.find("SGCT XML"), std::string::npos) << m;
  }
}

TEST(ImportDispatch, FormatOptionSkipsDetection) {
  ImportOptions o;
  o.format = SiteFormat::ParaView;
  const DisplayConfig cfg = importDisplayConfigText(
      "<pvx><Machine Name=\"w\" LowerLeft=\"-1 -1 -2\" LowerRight=\"1 -1 -2\" UpperRight=\"1 1 -2\"/></pvx>", "noext", o);
  ASSERT_EQ(cfg.walls.size(), 1u);
  EXPECT_EQ(cfg.walls[0].screen.normal, Vec3d(0, 0, 1));
}

TEST(ImportDispatch, LoadAnyReadsCavernJsonLikeLoadDisplayConfig) {
  const std::string file = ROOT + "display_configs/cave4.json";
  const DisplayConfig a = loadAnyDisplayConfig(file);
  const DisplayConfig b = loadDisplayConfig(file);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.sourceFormat, "cavern");
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (size_t i = 0; i < a.walls.size(); ++i) {
    EXPECT_EQ(a.walls[i].screen.lowerLeft, b.walls[i].screen.lowerLeft);
    EXPECT_EQ(a.walls[i].screen.upperLeft, b.walls[i].screen.upperLeft);
  }
  EXPECT_EQ(a.viewer.defaultHead.position, b.viewer.defaultHead.position);
}

TEST(ImportDispatch, AnImportWrittenAsCavernJsonReadsBack) {
  const DisplayConfig imported = loadAnyDisplayConfig(ROOT + "display_configs/sites/cave4.opencover.xml");
  const DisplayConfig back = parseDisplayConfig(writeDisplayConfigJson(imported), "back.json");
  EXPECT_EQ(back.up, UpAxis::PosZ);
  ASSERT_EQ(back.walls.size(), imported.walls.size());
  for (size_t i = 0; i < back.walls.size(); ++i) {
    EXPECT_EQ(back.walls[i].name, imported.walls[i].name);
    EXPECT_EQ(back.walls[i].screen.lowerLeft, imported.walls[i].screen.lowerLeft);
    EXPECT_EQ(back.walls[i].screen.lowerRight, imported.walls[i].screen.lowerRight);
    EXPECT_EQ(back.walls[i].screen.upperLeft, imported.walls[i].screen.upperLeft);
    EXPECT_EQ(back.walls[i].pixelWidth, imported.walls[i].pixelWidth);
  }
  EXPECT_EQ(back.viewer.eyes.leftEyeInHead, imported.viewer.eyes.leftEyeInHead);
  EXPECT_EQ(back.viewer.defaultHead.position, imported.viewer.defaultHead.position);
}

TEST(ImportDispatch, BadUnitsOptionIsAnError) {
  ImportOptions o;
  o.units = "furlong";
  try {
    importDisplayConfig(ROOT + "display_configs/sites/cave4.pvx", o);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m, cm, mm, in, ft"), std::string::npos) << e.what();
  }
  EXPECT_EQ(metresPerUnit("ft"), 0.3048);
  EXPECT_EQ(metresPerUnit("inches"), 0.0254);
  EXPECT_EQ(metresPerUnit("parsec"), std::nullopt);
}

}  // namespace
}  // namespace cavern
