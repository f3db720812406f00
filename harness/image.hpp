// CPU-side images: readback results, files written through OpenImageIO, and image error
// measured with OpenImageIO's ImageBufAlgo::compare.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace oit {

struct ImageRGBA8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major RGBA
  friend bool operator==(const ImageRGBA8&, const ImageRGBA8&) = default;
};

// Writes PNG, EXR, or any format OpenImageIO knows by the file's extension. Written to a
// temporary name and renamed, so an interrupted run never leaves a truncated file.
void write_image(const ImageRGBA8& image, const std::string& path);
// Single-channel 32-bit counts (e.g. depth complexity), as EXR/TIFF float or normalized PNG.
void write_counts(const std::vector<uint32_t>& counts, uint32_t width, uint32_t height,
                  const std::string& path);
ImageRGBA8 read_image(const std::string& path);

struct ImageError {
  double mean = 0, rms = 0, psnr = 0, max = 0;  // channel values in [0, 1]
  uint64_t pixels_over = 0;  // pixels with any channel off by more than the threshold
  double fraction_over = 0;
  int max_x = 0, max_y = 0;  // where the largest error is
  double threshold = 0;
};

// Compares `image` with `reference` (same size); `threshold` counts pixels over it (2/255 by
// default, the tolerance oitbench reports).
ImageError compare_images(const ImageRGBA8& image, const ImageRGBA8& reference,
                          double threshold = 2.0 / 255.0);

// How frames of one still view change from one to the next (the order fragments arrive in, not
// the scene, changed): pixels whose value differs between any two frames, and the largest
// change of a channel over the frames, in [0, 1]. Frames of different sizes: std::invalid_argument.
struct Flicker {
  uint64_t pixels = 0;
  double fraction = 0, max = 0;
};
Flicker measure_flicker(const std::vector<ImageRGBA8>& frames);

// Over a moving camera: per pixel and step, how much more or less a technique's image changed
// from the last frame than the reference's did (|change of the technique - change of the
// reference|, the largest channel's), over every pixel of every step: its mean, 99th
// percentile and share over 2/255, in [0, 1]. `frames` and `references` pair up.
struct PathFlicker {
  double mean = 0, p99 = 0, fraction_over = 0;
};
PathFlicker measure_path_flicker(const std::vector<ImageRGBA8>& frames,
                                 const std::vector<ImageRGBA8>& references);

// Per-pixel absolute difference, scaled to full range, as a heat map for galleries.
ImageRGBA8 difference_heatmap(const ImageRGBA8& image, const ImageRGBA8& reference);

}  // namespace oit
