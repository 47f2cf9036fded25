#include "roboflow/render/gl_context.h"

#include <dlfcn.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/render/render_error.h"

namespace roboflow::render {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(GlContextTest, AcquireReturnsTheOneContext) {
  GlContext& first = GlContext::Acquire();
  GlContext& second = GlContext::Acquire();
  EXPECT_EQ(&first, &second);
  EXPECT_FALSE(first.renderer().empty());
  EXPECT_THAT(first.version(), HasSubstr("Mesa"));
  EXPECT_GE(first.max_image_side(), 4096);
  EXPECT_GE(first.max_samples(), 1);
}

TEST(GlContextTest, AnotherThreadGetsAClearError) {
  GlContext::Acquire();
  std::string message;
  std::thread other([&message] {
    try {
      GlContext::Acquire();
    } catch (const RenderError& error) {
      message = error.what();
    }
  });
  other.join();
  EXPECT_THAT(message, StartsWith("rendering from thread "));
  EXPECT_THAT(message, HasSubstr("render from one thread per process"));
}

TEST(GlContextDeathTest, ForkedChildGetsAClearError) {
  GlContext::Acquire();
  // "fast" forks the process as it is, inherited context included.
  GTEST_FLAG_SET(death_test_style, "fast");
  EXPECT_EXIT(
      {
        try {
          GlContext::Acquire();
        } catch (const RenderError& error) {
          std::fputs(error.what(), stderr);
          std::_Exit(3);
        }
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(3), "was forked from it; a GL context does not survive fork");
}

TEST(GlContextDeathTest, LoadedEglIsRefused) {
  // "threadsafe" runs the statement in a fresh process, so EGL never enters
  // this one and no context exists yet over there.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        if (dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL) == nullptr) {
          std::fputs("libEGL.so.1 is not installed", stderr);
          std::_Exit(4);
        }
        try {
          GlContext::Acquire();
        } catch (const RenderError& error) {
          std::fputs(error.what(), stderr);
          std::_Exit(3);
        }
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(3), "libEGL is loaded in this process");
}

// The rendering binary must not drag in EGL (MuJoCo's loader would pick it)
// nor OpenCV's highgui (which brings GTK/Qt and their GL stacks).
TEST(GlContextTest, RenderingProcessLoadsNoEglAndNoHighgui) {
  core::ModelPtr model =
      core::LoadModelFromXml("<mujoco><worldbody><geom size='1 1 0.1' type='plane'/></worldbody></mujoco>");
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(*model);
  renderer.Render(*data, DefaultFreeCamera{}, {32, 24});
  std::ifstream maps("/proc/self/maps");
  ASSERT_TRUE(maps.is_open());
  std::string line;
  bool osmesa = false;
  while (std::getline(maps, line)) {
    EXPECT_THAT(line, ::testing::Not(HasSubstr("libEGL")));
    EXPECT_THAT(line, ::testing::Not(HasSubstr("opencv_highgui")));
    osmesa = osmesa || line.find("libOSMesa") != std::string::npos;
  }
  EXPECT_TRUE(osmesa);
}

// Unless the environment says otherwise, llvmpipe rasterizes on the
// rendering thread itself: rendering starts no raster thread (with
// LP_NUM_THREADS unset Mesa would start one per CPU, "llvmpipe-N", each with
// its own stack and malloc arena). A user's own setting is kept. The child's
// exit code says how many raster threads the process has after creating the
// context and drawing (Mesa's shader cache thread, "disk$0", is not one).
int RasterThreads() {
  int threads = 0;
  for (const std::filesystem::directory_entry& task :
       std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.starts_with("llvmpipe-")) ++threads;
  }
  return threads;
}

[[noreturn]] void RenderAndExitWithTheRasterThreads(const char* lp_num_threads) {
  if (lp_num_threads == nullptr) {
    ::unsetenv("LP_NUM_THREADS");
  } else {
    ::setenv("LP_NUM_THREADS", lp_num_threads, 1);
  }
  core::ModelPtr model =
      core::LoadModelFromXml("<mujoco><worldbody><geom size='1 1 0.1' type='plane'/></worldbody></mujoco>");
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(*model);
  renderer.Render(*data, DefaultFreeCamera{}, {64, 48});
  // 10 + the raster threads when LP_NUM_THREADS is as asked for ("0" when
  // it was unset), 99 when it is not.
  const char* now = std::getenv("LP_NUM_THREADS");
  const std::string expected = lp_num_threads == nullptr ? "0" : lp_num_threads;
  std::_Exit(now != nullptr && expected == now ? 10 + RasterThreads() : 99);
}

TEST(GlContextDeathTest, RenderingStartsNoRasterThreadsUnlessTheUserAsksForThem) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(RenderAndExitWithTheRasterThreads(nullptr), ::testing::ExitedWithCode(10), "");
  EXPECT_EXIT(RenderAndExitWithTheRasterThreads("2"), ::testing::ExitedWithCode(12), "");
}

}  // namespace
}  // namespace roboflow::render
