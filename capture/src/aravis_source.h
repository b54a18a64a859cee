// aravis:NAME, a GenICam camera (USB3 Vision, GigE Vision) through Aravis 0.8.
#pragma once

#include <memory>
#include <string>

#include "capture/source.h"

namespace capture {

std::unique_ptr<FrameSource> open_aravis_source(const std::string& spec, const std::string& name,
                                                const SourceOptions& options, std::string& error);

}  // namespace capture
