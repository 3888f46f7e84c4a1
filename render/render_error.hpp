#pragma once
#include <stdexcept>

namespace hexpen::render {

// No display, no GL 3.3, a GL call that failed, or a picture that cannot be written.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hexpen::render
