// writeImage()/readImage(): 8-bit files through OpenImageIO. Writes go to a temporary file in
// the target's directory and are renamed into place, so a crash never leaves a half PNG.
#include <cstdint>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "data/error.h"
#include "data/file_replace.h"
#include "data/io/file_checks.h"
#include "data/io/load_volume.h"

namespace easel {

namespace fs = std::filesystem;

void writeImage(const Image& image, const fs::path& path) {
  const std::string name = path.string();
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height))
    throw Error("cannot write " + name + ": image is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) + " pixels");
  std::vector<std::uint8_t> bytes(image.rgba.size() * 4);
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    for (int c = 0; c < 4; ++c) bytes[i * 4 + c] = toUnorm8(image.rgba[i][c]);

  // The plugin is chosen by the final name; the data goes to a unique name beside it.
  auto out = OIIO::ImageOutput::create(name);
  if (!out) throw Error("cannot write " + name + ": no image writer for this extension: " + OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // colour is not premultiplied
  const std::error_code ec = replaceFile(path, "", [&](const fs::path& tmp) {
    const bool ok = out->open(tmp.string(), spec) &&
                    out->write_image(OIIO::TypeDesc::UINT8, bytes.data()) && out->close();
    if (!ok) throw Error("cannot write " + name + ": " + out->geterror());
    out.reset();
  });
  if (ec)
    throw Error("cannot write " + name + ": moving the temporary file into place failed: " +
                ec.message());
}

Image readImage(const fs::path& path) {
  const std::string name = path.string();
  io::requireReadableFile(path, "image file");
  // Keep colour unassociated: OIIO would otherwise premultiply PNG colour by alpha on read.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(name, &config);
  if (!in) throw InputError(name, "cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, n = spec.nchannels;
  if (w <= 0 || h <= 0 || n <= 0 || double(w) * h > double(1 << 28))
    throw InputError(name, "image size " + std::to_string(w) + "x" + std::to_string(h) + " is not usable");
  std::vector<float> pixels(std::size_t(w) * h * n);
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw InputError(name, "cannot read image data: " + in->geterror());
  in->close();

  // Grey becomes RGB; a missing alpha is opaque.
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    const float* p = &pixels[i * n];
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    if (n >= 3) {
      v = {p[0], p[1], p[2], n >= 4 ? p[3] : 1.0f};
    } else {
      v = {p[0], p[0], p[0], n == 2 ? p[1] : 1.0f};
    }
    img.rgba[i] = v;
  }
  return img;
}

}  // namespace easel
