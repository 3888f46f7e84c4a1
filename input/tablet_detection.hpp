#pragma once
#include "input/evdev_recording.hpp"

namespace hexpen::input {

// A pen tablet as libinput and udev's input_id tell one: absolute X and Y with a pen tool key
// or a stylus button.
bool is_pen_tablet(const EvdevDevice& device);

}  // namespace hexpen::input
