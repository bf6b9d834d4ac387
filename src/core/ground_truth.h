#pragma once
// Per-frame ground truth of synthetic sequences (SEQ/gt/). Empty images mean "not available".
#include <cstdint>

#include "core/image.h"

namespace t3d {

// Why a pixel has no measured depth (NMD), per the sensor model.
enum NmdLabel : std::uint8_t {
  kNmdValid = 0,       // measured
  kNmdShadow = 1,      // hidden from the projector (occlusion shadow, right of occluders)
  kNmdOutOfRange = 2,  // z < 0.5 m or z > 4.5 m
  kNmdGrazing = 3,     // angle of incidence over 80 degrees
  kNmdMaterial = 4,    // very dark or specular material
  kNmdDropout = 5,     // sparse dropouts along depth edges
};

struct GroundTruthFrame {
  Image<float> depth;                // noise-free depth, metres, 0 where nothing is hit
  Image<float> alpha;                // foreground coverage in [0, 1]
  Image<Rgb8> foreground;            // foreground-only colour where alpha > 0
  Image<std::uint8_t> nmd_label;     // NmdLabel per pixel
  Image<std::uint16_t> object_id;    // id of the visible object, 0 = none
  bool empty() const { return depth.empty() && alpha.empty(); }
};

}  // namespace t3d
