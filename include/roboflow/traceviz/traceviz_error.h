#pragma once

#include <stdexcept>

namespace roboflow::traceviz {

// Every failure of the trace-image code (an empty or malformed image, frames
// of different sizes, a sim time that goes backwards, a file that cannot be
// written, bad options) is reported with this exception, whose what() says
// what is wrong and what to fix. Like render::RenderError, callers at module
// boundaries (the run engine, the CLI) catch it and turn it into their status.
class TraceImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace roboflow::traceviz
