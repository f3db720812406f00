#include "harness/image.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace oit {
namespace {

void write_buffer(const OIIO::ImageBuf& buf, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // Keep the extension last so OpenImageIO picks the format from the temporary name too.
  const fs::path tmp =
      target.parent_path() / (".tmp-" + target.stem().string() + target.extension().string());
  if (!buf.write(tmp.string()))
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, buf.geterror()));
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot write {}: {}", path, ec.message()));
}

OIIO::ImageBuf wrap(const ImageRGBA8& image) {
  OIIO::ImageSpec spec(int(image.width), int(image.height), 4, OIIO::TypeDesc::UINT8);
  // Pixels are written as they are: no (un)premultiplication on the way to the file.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageBuf(spec, const_cast<uint8_t*>(image.pixels.data()));
}

}  // namespace

void write_image(const ImageRGBA8& image, const std::string& path) {
  write_buffer(wrap(image), path);
}

void write_counts(const std::vector<uint32_t>& counts, uint32_t width, uint32_t height,
                  const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool is_float = ext == ".exr" || ext == ".tif" || ext == ".tiff";
  OIIO::ImageBuf buf(OIIO::ImageSpec(int(width), int(height), 1,
                                     is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16));
  if (is_float) {
    std::vector<float> f(counts.begin(), counts.end());
    buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, f.data());
  } else {
    // 16-bit PNG holds counts exactly up to 65535.
    std::vector<uint16_t> v(counts.size());
    std::transform(counts.begin(), counts.end(), v.begin(),
                   [](uint32_t c) { return uint16_t(std::min<uint32_t>(c, 65535)); });
    buf.set_pixels(buf.roi(), OIIO::TypeDesc::UINT16, v.data());
  }
  write_buffer(buf, path);
}

ImageRGBA8 read_image(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf buf(path, 0, 0, nullptr, &config);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8))
    throw std::runtime_error(fmt::format("cannot read {}: {}", path, buf.geterror()));
  const auto& spec = buf.spec();
  ImageRGBA8 img{uint32_t(spec.width), uint32_t(spec.height), {}};
  img.pixels.resize(size_t(spec.width) * spec.height * 4, 255);
  OIIO::ROI roi = buf.roi();
  roi.chbegin = 0;
  roi.chend = std::min(spec.nchannels, 4);
  buf.get_pixels(roi, OIIO::TypeDesc::UINT8, img.pixels.data(), 4);
  return img;
}

Flicker measure_flicker(const std::vector<ImageRGBA8>& frames) {
  Flicker f;
  if (frames.empty()) return f;
  const ImageRGBA8& first = frames.front();
  for (const ImageRGBA8& im : frames)
    if (im.width != first.width || im.height != first.height)
      throw std::invalid_argument("flicker: frames differ in size");
  const size_t pixels = size_t(first.width) * first.height;
  int widest = 0;
  for (size_t p = 0; p < pixels; ++p) {
    int span = 0;
    for (int c = 0; c < 4; ++c) {
      uint8_t lo = 255, hi = 0;
      for (const ImageRGBA8& im : frames) {
        const uint8_t v = im.pixels[4 * p + c];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      span = std::max(span, int(hi) - int(lo));
    }
    f.pixels += span > 0;
    widest = std::max(widest, span);
  }
  f.fraction = pixels ? double(f.pixels) / double(pixels) : 0.0;
  f.max = widest / 255.0;
  return f;
}

PathFlicker measure_path_flicker(const std::vector<ImageRGBA8>& frames,
                                 const std::vector<ImageRGBA8>& references) {
  if (frames.size() != references.size())
    throw std::invalid_argument("path flicker: as many frames as references");
  PathFlicker f;
  if (frames.size() < 2) return f;
  std::vector<uint32_t> histogram(256, 0);  // of |change - reference's change|, in 1/255
  uint64_t count = 0, sum = 0;
  for (size_t t = 1; t < frames.size(); ++t) {
    const ImageRGBA8 *a = &frames[t - 1], *b = &frames[t], *ra = &references[t - 1],
                     *rb = &references[t];
    for (const ImageRGBA8* im : {a, b, ra, rb})
      if (im->width != a->width || im->height != a->height)
        throw std::invalid_argument("path flicker: frames differ in size");
    const size_t pixels = size_t(a->width) * a->height;
    for (size_t p = 0; p < pixels; ++p) {
      int worst = 0;
      for (int c = 0; c < 4; ++c) {
        const size_t i = 4 * p + c;
        const int mine = std::abs(int(b->pixels[i]) - int(a->pixels[i]));
        const int theirs = std::abs(int(rb->pixels[i]) - int(ra->pixels[i]));
        worst = std::max(worst, std::abs(mine - theirs));
      }
      ++histogram[worst];
      sum += worst;
      ++count;
    }
  }
  f.mean = double(sum) / double(count) / 255.0;
  uint64_t seen = 0, over = 0;
  bool found = false;
  for (int v = 0; v < 256; ++v) {
    seen += histogram[v];
    if (v > 2) over += histogram[v];
    if (!found && double(seen) >= 0.99 * double(count)) {
      f.p99 = v / 255.0;
      found = true;
    }
  }
  f.fraction_over = double(over) / double(count);
  return f;
}

ImageError compare_images(const ImageRGBA8& image, const ImageRGBA8& reference, double threshold) {
  if (image.width != reference.width || image.height != reference.height)
    throw std::invalid_argument(fmt::format("image {}x{} compared with reference {}x{}",
                                            image.width, image.height, reference.width,
                                            reference.height));
  const OIIO::ImageBuf a = wrap(image), b = wrap(reference);
  // failthresh counts the pixels over the threshold; warnthresh is not used.
  const auto r = OIIO::ImageBufAlgo::compare(a, b, float(threshold), 1.0f);
  ImageError e;
  e.mean = r.meanerror;
  e.rms = r.rms_error;
  e.psnr = std::isfinite(r.PSNR) ? r.PSNR : 999.0;  // identical images: report a finite cap
  e.max = r.maxerror;
  e.max_x = r.maxx;
  e.max_y = r.maxy;
  e.pixels_over = r.nfail;
  e.fraction_over = double(r.nfail) / double(uint64_t(image.width) * image.height);
  e.threshold = threshold;
  return e;
}

ImageRGBA8 difference_heatmap(const ImageRGBA8& image, const ImageRGBA8& reference) {
  ImageRGBA8 out{image.width, image.height, std::vector<uint8_t>(image.pixels.size())};
  for (size_t p = 0; p + 3 < image.pixels.size(); p += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(image.pixels[p + c]) - reference.pixels[p + c]));
    // Black: exact; through red to yellow as the error grows (8 levels saturate at 32/255).
    const int v = std::min(255, d * 8);
    out.pixels[p] = uint8_t(v);
    out.pixels[p + 1] = uint8_t(std::max(0, v * 2 - 255));
    out.pixels[p + 2] = 0;
    out.pixels[p + 3] = 255;
  }
  return out;
}

}  // namespace oit
