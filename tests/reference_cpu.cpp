// The GPU reference (linked-list, exact) against the independent CPU rasterizer.
#include "reference/cpu_rasterizer.hpp"

#include "scenes/catalog.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test {
namespace {

class ReferenceTest : public GpuTest {};

TEST_F(ReferenceTest, LinkedListMatchesCpuRasterizer) {
  const Extent extent{256, 192};
  const Scene scene = make_scene("quads");
  const CpuFrame cpu = render_cpu_reference(scene, extent.width, extent.height);
  const ImageRGBA8& gpu_image = runner().reference("quads", extent);
  const ImageError e = compare_images(gpu_image, cpu.image);
  std::cout << "GPU reference vs CPU rasterizer: max error " << e.max << " at (" << e.max_x << ", "
            << e.max_y << "), rmse " << e.rms << ", " << e.pixels_over << " pixels over 2/255 ("
            << 100 * e.fraction_over << "%)\n";
  EXPECT_LE(e.fraction_over, 0.001) << "at least 99.9% of pixels within 2/255";
  if (HasFailure()) {
    write_image(gpu_image, "reference_gpu.png");
    write_image(cpu.image, "reference_cpu.png");
    write_image(difference_heatmap(gpu_image, cpu.image), "reference_diff.png");
  }
}

TEST_F(ReferenceTest, DepthComplexityMatchesCpuCount) {
  const Extent extent{256, 192};
  const CpuFrame cpu = render_cpu_reference(make_scene("quads"), extent.width, extent.height);
  const DepthComplexity dc = runner().complexity("quads", extent);
  uint64_t cpu_total = 0, differing = 0;
  for (size_t i = 0; i < cpu.depth_complexity.size(); ++i) {
    cpu_total += cpu.depth_complexity[i];
    differing += cpu.depth_complexity[i] != dc.counts[i];
  }
  std::cout << "fragments: GPU " << dc.total << ", CPU " << cpu_total << "; pixels differing "
            << differing << "\n";
  EXPECT_LE(double(differing), 0.001 * double(extent.pixels()));
  EXPECT_NEAR(double(dc.total), double(cpu_total), 0.001 * double(cpu_total));
}

}  // namespace
}  // namespace oit::test
