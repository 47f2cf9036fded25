#pragma once

#include <string>
#include <thread>

#include <sys/types.h>

namespace roboflow::render {

// The process's one OSMesa (Mesa llvmpipe) GL context, which every
// OffscreenRenderer draws with.
//
// It is created lazily by the first Acquire() and made current on the calling
// thread, which becomes the process's rendering thread: an OSMesa context is
// current on one thread, and MuJoCo's renderer keeps no per-thread state, so
// all rendering of a process happens on that thread. It lives until the
// process exits (it is never destroyed, so renderers that are themselves
// static never outlive it).
//
// Create it AFTER any fork(): a GL context does not survive into a child, so a
// child that inherited one gets a RenderError instead of undefined behaviour.
// Parallel rendering means several processes, not several threads; each
// rasterizes on its rendering thread (LP_NUM_THREADS=0, set at creation
// unless the environment sets it).
//
// No libEGL may be loaded in a rendering process: MuJoCo's GL loader prefers
// EGL when it finds it and then fails under OSMesa ("gladLoadGL error").
// Acquire() checks this and says so.
class GlContext {
 public:
  // The context, created on first use. Throws RenderError when it cannot be
  // made, when called from a thread other than the one that created it, or
  // in a process forked after it was created.
  static GlContext& Acquire();

  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6,
  // 256 bits)" and "4.5 (Compatibility Profile) Mesa 22.3.6"; for logs.
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  // Largest image side the context can render (GL_MAX_RENDERBUFFER_SIZE).
  int max_image_side() const { return max_image_side_; }
  // Most multisamples an offscreen buffer can have (GL_MAX_SAMPLES).
  int max_samples() const { return max_samples_; }

 private:
  GlContext();
  void CheckUsable() const;

  void* context_ = nullptr;          // OSMesaContext
  unsigned char* buffer_ = nullptr;  // OSMesa's window buffer (MuJoCo draws to its own FBO)
  std::thread::id thread_;
  pid_t pid_ = 0;
  std::string renderer_;
  std::string version_;
  int max_image_side_ = 0;
  int max_samples_ = 0;
};

}  // namespace roboflow::render
