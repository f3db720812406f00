// hybrid: hybrid transparency (Maule et al., I3D 2013), the k-buffer with a tail: what the
// k nearest displace is accumulated unsorted (a weight-1 weighted blend into RGBA16F and an R16
// revealage: techniques/tail.hpp) and composited behind them, so nothing is lost but the
// tail's order. The class is the k-buffer's (techniques/k_buffer/), told so.
#include "techniques/k_buffer/k_buffer.hpp"

namespace oit::hybrid {

OIT_REGISTER_TECHNIQUE(
    KBuffer,
    {.name = "hybrid",
     .summary = "the k nearest sorted (a k-buffer), the rest accumulated unsorted behind them",
     .paper = "Maule et al. 2013, Hybrid Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"arrays", "blended"},
     .knobs = {k_knob()},
     .passes = {"clear", "build", "resolve"},
     .one_sample_why = "its slots hold one depth per pixel",
     .needs = joined({k_buffer_needs()}, tail_needs(/*every_setting=*/true)),
     // Measured on lavapipe at 160x120 (docs/techniques.md), as weighted-blended's: 1.3x the RMSE
     // (0.001 at least) and the fraction seen plus 1%; where k = 8 covers every pixel nothing
     // reaches the tail and it is exact (0.2% of pixels allowed for other rasterizers' edges).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 1e-3, 0.002},
                      {"teapot:tess=4", 1e-3, 0.002},
                      {"dragon:res=4", 1e-3, 0.002},
                      {"layers:n=64", 0.0063, 1.0},
                      {"intersecting", 1e-3, 0.011},
                      {"many-draws", 0.0018, 0.015},
                      {"coplanar", 1e-3, 0.002},
                      {"faint", 1e-3, 0.002},
                      {"dense", 1e-3, 0.002},
                      {"mecha", 1e-3, 0.002},
                      {"clustered", 1e-3, 0.002},
                      {"particles", 0.0035, 0.084},
                      {"foliage", 1e-3, 0.002},
                      {"glass", 1e-3, 0.002}},
     .create = [] { return std::make_unique<KBuffer>(true); }});

}  // namespace oit::hybrid
