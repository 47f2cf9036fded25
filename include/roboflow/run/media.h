#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "roboflow/interpreter/trace.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/render/offscreen_renderer.h"

// Pictures of a run for people (`roboflow run --images / --video`), drawn
// with roboflow::traceviz (docs/trace_images.md): per transition, every
// observer camera of the scenario with a caption, and the head camera, with
// the boxes perception found (matched ones labelled with their landmark) when
// the transition perceived; a contact sheet of them all; and an observer
// video sampled at a fixed rate of simulated time.
namespace roboflow::run {

struct MediaOptions {
  bool images = true;
  bool video = false;
  std::string program;  // the program's name, for captions
  render::ImageSize size{640, 480};
  render::ImageSize video_size{480, 360};
  double video_interval = 0.5;  // s of simulated time per video frame
};

class TraceMedia {
 public:
  TraceMedia(procedures::SimWorld& sim, std::filesystem::path out, MediaOptions options);
  ~TraceMedia();

  // The state before the first transition, as image 0.
  void Start();
  // Pictures after `record`'s transition; returns their paths relative to `out`.
  nlohmann::json Transition(const interpreter::TraceRecord& record);
  // Records video frames while the world steps (a frame hook of the world).
  void AttachVideo();
  // Ends the video and writes the contact sheet; removes the frame hook.
  void Finish();
  // The video's file relative to `out` ("video.mp4" or "video.gif"), once written.
  std::optional<std::string> video_file() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roboflow::run
