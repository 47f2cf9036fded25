#pragma once

#include <stdexcept>

namespace roboflow::render {

// Everything that can go wrong while rendering is reported with this
// exception, whose what() says what to fix: an unknown camera name, a bad
// image size, a GL context that cannot be made (or is used from the wrong
// thread or process), an image that cannot be written. MuJoCo errors raised
// inside the renderer (core::MujocoError) are caught and rethrown as
// RenderError. Callers at module boundaries (perception, CLI) catch it and turn
// it into their status.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace roboflow::render
