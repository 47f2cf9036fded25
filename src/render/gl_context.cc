#include "roboflow/render/gl_context.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

#include <GL/osmesa.h>
#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <sstream>

#include "roboflow/render/render_error.h"

namespace roboflow::render {
namespace {

// MuJoCo draws into its own offscreen framebuffer object; OSMesa only needs
// some window buffer to make the context current.
constexpr int kWindowBufferSide = 16;

std::string ThreadName(std::thread::id id) {
  std::ostringstream text;
  text << id;
  return text.str();
}

std::string GlString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text == nullptr ? std::string("unknown") : std::string(reinterpret_cast<const char*>(text));
}

// MuJoCo's glad loader looks for eglGetProcAddress in the process before
// OSMesaGetProcAddress; with libEGL loaded it binds EGL functions that have no
// context and mjr_makeContext fails with a bare "gladLoadGL error".
bool EglLoaded() {
  for (const char* name : {"libEGL.so.1", "libEGL.so"}) {
    void* handle = dlopen(name, RTLD_NOW | RTLD_NOLOAD);
    if (handle != nullptr) {
      dlclose(handle);
      return true;
    }
  }
  return false;
}

}  // namespace

GlContext& GlContext::Acquire() {
  // Deliberately leaked: renderers with static storage may be destroyed
  // after any static context would have been, and GL resources can only be
  // freed while the context exists. The process's exit releases it.
  static GlContext* context = nullptr;
  static std::mutex creation;
  {
    std::lock_guard<std::mutex> lock(creation);
    if (context == nullptr) context = new GlContext();
  }
  context->CheckUsable();
  return *context;
}

GlContext::GlContext() : thread_(std::this_thread::get_id()), pid_(getpid()) {
  if (EglLoaded()) {
    throw RenderError(
        "cannot render: libEGL is loaded in this process, and MuJoCo's GL loader would pick it over "
        "OSMesa; remove whatever links or loads libEGL (e.g. OpenCV highgui, GLFW) from the rendering "
        "binary");
  }
  // llvmpipe rasterizes on LP_NUM_THREADS threads of its own, by default
  // one per CPU. Unless the user chose a number, it rasterizes on the
  // calling thread instead (0): a batch runs one worker process per core,
  // so raster threads would only compete with the other workers, and each
  // thread costs its own stack and malloc arena (docs/rendering.md). Pixels
  // do not depend on it: every tile is rasterized by the same code.
  ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  // RGBA colour, 24-bit depth, 8-bit stencil, no accumulation buffer: what
  // MuJoCo's renderer asks of a window. A compatibility context, because
  // MuJoCo 2.2 draws with fixed-function GL.
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) {
    throw RenderError(
        "cannot create an OSMesa GL context (OSMesaCreateContextExt failed); is Mesa's libOSMesa "
        "(Debian libosmesa6) installed and is GALLIUM_DRIVER unset or llvmpipe?");
  }
  buffer_ = new unsigned char[kWindowBufferSide * kWindowBufferSide * 4];
  if (OSMesaMakeCurrent(context, buffer_, GL_UNSIGNED_BYTE, kWindowBufferSide, kWindowBufferSide) == 0) {
    OSMesaDestroyContext(context);
    delete[] buffer_;
    throw RenderError("cannot make the OSMesa GL context current (OSMesaMakeCurrent failed)");
  }
  context_ = context;
  renderer_ = GlString(GL_RENDERER);
  version_ = GlString(GL_VERSION);
  GLint max_renderbuffer = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
  GLint max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  max_image_side_ = std::min({max_renderbuffer, max_viewport[0], max_viewport[1]});
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  max_samples_ = max_samples;
}

void GlContext::CheckUsable() const {
  if (getpid() != pid_) {
    throw RenderError(fmt::format(
        "the OSMesa GL context was created in process {} and this process ({}) was forked from it; "
        "a GL context does not survive fork: render only in processes that did not render before "
        "forking",
        pid_, getpid()));
  }
  if (std::this_thread::get_id() != thread_) {
    throw RenderError(fmt::format(
        "rendering from thread {}, but the process's OSMesa GL context is current on thread {} (the "
        "first one that rendered); render from one thread per process",
        ThreadName(std::this_thread::get_id()), ThreadName(thread_)));
  }
}

}  // namespace roboflow::render
