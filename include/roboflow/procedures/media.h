#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "roboflow/procedures/sim_world.h"
#include "roboflow/render/offscreen_renderer.h"

// Pictures of a run for people (`roboflow run --images / --video`): per
// transition, every observer camera of the scenario (report preset) and the
// head camera as perception sees it, as PNGs in <out>/images/; and an observer
// video in <out>/video.mp4. Plain frames: annotated overlays are not drawn here.
namespace roboflow::procedures {

struct MediaOptions {
  bool images = true;
  bool video = false;
  render::ImageSize size{640, 480};
  render::ImageSize video_size{480, 360};
  double video_interval = 0.2;  // s of simulated time per video frame
};

class TraceMedia {
 public:
  TraceMedia(SimWorld& sim, std::filesystem::path out, MediaOptions options);
  ~TraceMedia();

  // The state before the first transition, as step 0.
  void Start();
  // Frames after transition `step`; returns their paths relative to `out`.
  nlohmann::json Transition(int step);
  // Records video frames while the world steps (a frame hook of the world).
  void AttachVideo();
  // Ends the video; removes the frame hook.
  void Finish();
  bool video_written() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roboflow::procedures
