#include "roboflow/core/mujoco.h"

#include "roboflow/core/data_pages.h"

#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>

#include <fmt/format.h>

namespace roboflow::core {
namespace {

thread_local std::vector<std::string> t_warnings;

void ThrowOnError(const char* message) { throw MujocoError(fmt::format("MuJoCo error: {}", message)); }

// MuJoCo's VFS is a large fixed-size struct (~2 MB); keep it off the stack and
// release its buffers however we leave.
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};
using VfsPtr = std::unique_ptr<mjVFS, VfsDeleter>;

void AddToVfs(mjVFS* vfs, std::string_view name, std::string_view contents) {
  const std::string file_name(name);
  const int status = mj_makeEmptyFileVFS(vfs, file_name.c_str(), static_cast<int>(contents.size()));
  if (status == 1) throw MujocoError("MuJoCo VFS is full while adding " + file_name);
  if (status == 2) throw MujocoError("file added twice to the MuJoCo VFS: " + file_name);
  const int index = mj_findFileVFS(vfs, file_name.c_str());
  std::memcpy(vfs->filedata[index], contents.data(), contents.size());
}

ModelPtr CheckedLoad(const char* file_name, const mjVFS* vfs, const std::string& what) {
  std::array<char, 2048> error{};
  mjModel* model = mj_loadXML(file_name, vfs, error.data(), static_cast<int>(error.size()));
  if (model == nullptr) {
    throw MujocoError(fmt::format("cannot compile {}: {}", what, error.data()));
  }
  return ModelPtr(model);
}

constexpr std::array<const char*, mjNWARNING> kWarningNames = {"near-singular inertia",
                                                               "contact buffer full",
                                                               "constraint buffer full",
                                                               "visual geom buffer full",
                                                               "bad qpos",
                                                               "bad qvel",
                                                               "bad qacc",
                                                               "bad ctrl"};

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    mju_user_error = ThrowOnError;
    mju_user_warning = RecordMujocoWarning;
  });
}

void RecordMujocoWarning(const char* message) { t_warnings.emplace_back(message); }

std::vector<std::string> TakeMujocoWarnings() {
  std::vector<std::string> taken;
  taken.swap(t_warnings);
  return taken;
}

ModelPtr LoadModelFromXml(std::string_view xml, const std::vector<VirtualFile>& files,
                          std::string_view main_file_name) {
  InstallMujocoHandlers();
  VfsPtr vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  AddToVfs(vfs.get(), main_file_name, xml);
  for (const VirtualFile& file : files) AddToVfs(vfs.get(), file.name, file.contents);
  return CheckedLoad(std::string(main_file_name).c_str(), vfs.get(), std::string(main_file_name));
}

ModelPtr LoadModelFromFile(const std::string& path) {
  InstallMujocoHandlers();
  return CheckedLoad(path.c_str(), nullptr, path);
}

namespace {

// Gives the whole pages inside [begin, begin + bytes) back to the kernel.
// For private anonymous memory (malloc's) their contents stay what they
// were if they were zeros: the next touch maps a fresh zero page.
void ReleaseZeroPages(void* begin, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto start = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
  const auto end = (reinterpret_cast<std::uintptr_t>(begin) + bytes) / page * page;
  if (end > start) ::madvise(reinterpret_cast<void*>(start), end - start, MADV_DONTNEED);
}

}  // namespace

void ReleaseZeroConstraintPages(const mjModel* model, mjData* data) {
  const auto rows = static_cast<std::size_t>(model->njmax);
  const auto dofs = static_cast<std::size_t>(model->nv);
  // MuJoCo 2.2.2 lays the arena out in mjxmacro.h's order: from the contacts
  // (nconmax) to efc_AR every array is a contact or constraint array (and
  // efc_JT's nv row counts), zero after mj_makeData or mj_resetData, written
  // only up to ncon and nefc. Whole pages of that span go at once, not only
  // those inside each of its large arrays (in a four-cup scene the small
  // ones and the contacts are another ~0.6 MB per mjData).
  const auto* span_begin = reinterpret_cast<const char*>(data->contact);
  const auto* span_end = reinterpret_cast<const char*>(data->efc_AR + rows * rows);
  const auto* arena_end = static_cast<const char*>(data->buffer) + data->nbuffer;
  if (span_begin < reinterpret_cast<const char*>(data->efc_type) &&
      reinterpret_cast<const char*>(data->efc_type) < reinterpret_cast<const char*>(data->efc_AR) &&
      span_end <= arena_end) {
    ReleaseZeroPages(data->contact, static_cast<std::size_t>(span_end - span_begin));
    ReleaseZeroPages(data->efc_vel, sizeof(mjtNum) * rows);
    ReleaseZeroPages(data->efc_aref, sizeof(mjtNum) * rows);
    return;
  }
  ReleaseZeroPages(data->efc_AR, sizeof(mjtNum) * rows * rows);
  ReleaseZeroPages(data->efc_AR_colind, sizeof(int) * rows * rows);
  ReleaseZeroPages(data->efc_J, sizeof(mjtNum) * rows * dofs);
  ReleaseZeroPages(data->efc_JT, sizeof(mjtNum) * rows * dofs);
  ReleaseZeroPages(data->efc_J_colind, sizeof(int) * rows * dofs);
  ReleaseZeroPages(data->efc_JT_colind, sizeof(int) * rows * dofs);
}

DataPtr MakeData(const mjModel* model) {
  InstallMujocoHandlers();
  mjData* data = mj_makeData(model);
  if (data == nullptr) throw MujocoError("mj_makeData failed (out of memory?)");
  // A run holds ~10 mjData (the simulation's, the planners' and IK's
  // scratch, the pictures' snapshot), and mj_makeData zeroes each whole
  // arena, making every page resident, though most of it is the constraint
  // arrays sized by the scene's bound njmax, of which MuJoCo writes only the
  // rows in use (data_pages.h).
  ReleaseZeroConstraintPages(model, data);
  return DataPtr(data);
}

CollisionScratch MakeCollisionScratch(const mjModel& model) {
  CollisionScratch scratch{model, nullptr};
  scratch.model.njmax = 1;
  scratch.data = MakeData(&scratch.model);
  return scratch;
}

std::optional<std::string> DescribeDataWarnings(const mjData* data) {
  std::string text;
  for (int i = 0; i < mjNWARNING; ++i) {
    const mjWarningStat& stat = data->warning[i];
    if (stat.number == 0) continue;
    if (!text.empty()) text += "; ";
    text +=
        fmt::format("{} (x{}, info {})", kWarningNames[static_cast<size_t>(i)], stat.number, stat.lastinfo);
  }
  if (text.empty()) return std::nullopt;
  return text;
}

void ClearDataWarnings(mjData* data) {
  for (int i = 0; i < mjNWARNING; ++i) {
    data->warning[i].number = 0;
    data->warning[i].lastinfo = 0;
  }
}

}  // namespace roboflow::core
