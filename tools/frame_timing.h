// The --time figures every GPU command prints: a frame run again and again with the GPU
// finished after each (the wall clock, what llvmpipe's work costs) and the effects' timer
// queries per technique (on llvmpipe those see flushes, not the rasterisation).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "runtime/device.h"
#include "runtime/effect.h"

namespace fx9_tools {

struct FrameTiming {
  std::vector<double> wall_ms;           // sorted
  std::map<std::string, double> gpu_ms;  // per technique, mean per frame
  double median_ms() const { return wall_ms.empty() ? 0 : wall_ms[wall_ms.size() / 2]; }
};

// Runs `frame` (which returns "" or an error) `frames` times with timer queries on in `effects`;
// "" or the first error.
std::string time_frames(rt::Device& device, const std::vector<rt::Effect*>& effects, int frames,
                        const std::function<std::string()>& frame, FrameTiming& out);

}  // namespace fx9_tools
