#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

namespace roboflow::core {

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// An mju_error raised inside MuJoCo, or a model that failed to compile.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Replaces MuJoCo's default handlers, which print "Press Enter to exit",
// wait on stdin and call exit(1): errors throw MujocoError instead, warnings
// are recorded for the calling thread (see TakeMujocoWarnings). Idempotent;
// every entry point that uses MuJoCo calls it.
void InstallMujocoHandlers();

// The warnings MuJoCo reported through mju_warning on this thread since the
// last call, oldest first. Clears the record.
std::vector<std::string> TakeMujocoWarnings();
// Adds a warning to this thread's record, as the installed handler does; for
// handlers that wrap the default one (e.g. the test main).
void RecordMujocoWarning(const char* message);

// A file handed to the MJCF compiler from memory: meshes, textures, includes.
// MuJoCo matches VFS names without their directory.
struct VirtualFile {
  std::string name;
  std::string contents;
};

// Compiles MJCF text (plus in-memory files) into a model. Throws MujocoError
// with the compiler's message on failure.
ModelPtr LoadModelFromXml(std::string_view xml, const std::vector<VirtualFile>& files = {},
                          std::string_view main_file_name = "model.xml");
// Compiles an MJCF file from disk; includes resolve relative to it.
ModelPtr LoadModelFromFile(const std::string& path);

DataPtr MakeData(const mjModel* model);

// A description of every warning counter MuJoCo raised on this data (e.g.
// "bad qacc (x1 at dof 3)"), or nullopt when there are none. Any of them means
// the simulation can no longer be trusted.
std::optional<std::string> DescribeDataWarnings(const mjData* data);
void ClearDataWarnings(mjData* data);

}  // namespace roboflow::core
