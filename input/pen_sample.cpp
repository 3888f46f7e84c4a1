#include "input/pen_sample.hpp"

namespace hexpen::input {

std::string_view tool_name(Tool tool) {
  switch (tool) {
    case Tool::None: return "none";
    case Tool::Pen: return "pen";
    case Tool::Eraser: return "eraser";
    case Tool::Brush: return "brush";
    case Tool::Pencil: return "pencil";
    case Tool::Airbrush: return "airbrush";
    case Tool::Mouse: return "mouse";
    case Tool::Lens: return "lens";
    case Tool::Finger: return "finger";
  }
  return "none";
}

}  // namespace hexpen::input
