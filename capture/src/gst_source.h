// The GStreamer-backed sources (file:, gst:, v4l2:), opened by open_source.
#pragma once

#include <memory>
#include <string>

#include "capture/source.h"

namespace capture {

std::unique_ptr<FrameSource> open_gst_source(const std::string& spec, const std::string& kind,
                                             const std::string& rest, const SourceOptions& options,
                                             std::string& error);

}  // namespace capture
