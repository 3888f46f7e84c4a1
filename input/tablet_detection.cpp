#include "input/tablet_detection.hpp"

#include <linux/input-event-codes.h>

namespace hexpen::input {

bool is_pen_tablet(const EvdevDevice& d) {
  return d.has_abs(ABS_X) && d.has_abs(ABS_Y) && (d.has_key(BTN_TOOL_PEN) || d.has_key(BTN_STYLUS));
}

}  // namespace hexpen::input
