#include "frame_timing.h"

#include <algorithm>
#include <chrono>

namespace fx9_tools {

std::string time_frames(rt::Device& device, const std::vector<rt::Effect*>& effects, int frames,
                        const std::function<std::string()>& frame, FrameTiming& out) {
  out = {};
  for (rt::Effect* fx : effects) fx->set_timing(true);
  std::string error;
  for (int f = 0; f < frames && error.empty(); ++f) {
    auto t0 = std::chrono::steady_clock::now();
    error = frame();
    device.gl().Finish();
    out.wall_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    for (rt::Effect* fx : effects)
      for (const rt::PassTiming& t : fx->take_timings())
        out.gpu_ms[t.technique] += t.milliseconds / frames;
  }
  for (rt::Effect* fx : effects) fx->set_timing(false);
  std::sort(out.wall_ms.begin(), out.wall_ms.end());
  return error;
}

}  // namespace fx9_tools
