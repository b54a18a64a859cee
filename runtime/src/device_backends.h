// The device implementations; create_device in device.cpp is the one place that picks them.
#pragma once

#include <memory>
#include <string>

#include "runtime/device.h"

namespace rt {

std::unique_ptr<Device> create_osmesa_device(std::string& error);
std::unique_ptr<Device> create_egl_device(std::string& error);

}  // namespace rt
