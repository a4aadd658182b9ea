// Image output through OpenImageIO.
#include "cavern/present/ImageWriter.h"

#include <OpenImageIO/imageio.h>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

void writeImage(const std::filesystem::path& path, const OIIO::ImageSpec& spec, const void* data) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw Error("cannot write " + path.string() + ": no image writer for this extension (" + OIIO::geterror() + ")");
  if (!out->open(path.string(), spec))
    throw Error("cannot write " + path.string() + ": " + out->geterror() + " (does the folder exist and is it writable?)");
  if (!out->write_image(spec.format, data)) throw Error("cannot write " + path.string() + ": " + out->geterror());
  if (!out->close()) throw Error("cannot write " + path.string() + ": " + out->geterror());
}

}  // namespace

void writeColourPng(const std::filesystem::path& path, const raster::Target& target) {
  Rgb8Image img;
  img.width = target.width;
  img.height = target.height;
  img.rgb.resize(static_cast<size_t>(target.width) * target.height * 3);
  for (size_t i = 0, n = target.colour.size(); i < n; ++i) {
    const uint32_t c = target.colour[i];
    img.rgb[3 * i + 0] = static_cast<uint8_t>(c & 0xFF);
    img.rgb[3 * i + 1] = static_cast<uint8_t>((c >> 8) & 0xFF);
    img.rgb[3 * i + 2] = static_cast<uint8_t>((c >> 16) & 0xFF);
  }
  writePng(path, img);
}

void writePng(const std::filesystem::path& path, const Rgb8Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("png:compressionLevel", 6);
  writeImage(path, spec, image.rgb.data());
}

void writeFloatExr(const std::filesystem::path& path, int width, int height, const std::vector<float>& values,
                   const char* channel) {
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {channel};
  spec.attribute("compression", "zip");
  writeImage(path, spec, values.data());
}

void writeUintExr(const std::filesystem::path& path, int width, int height, const std::vector<uint32_t>& values,
                  const char* channel) {
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::UINT32);
  spec.channelnames = {channel};
  spec.attribute("compression", "zip");
  writeImage(path, spec, values.data());
}

}  // namespace cavern
