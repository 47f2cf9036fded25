// Test helper: everything an mjData holds, as bytes, to show that a call
// wrote nothing into it (drawing, perceiving, solving IK on a live
// simulation) and, when it did, which arrays it wrote.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

namespace roboflow::test_support {

// The arena of an mjData (every array: state, warm start, derived
// quantities) and the counters kept outside it.
class DataBytes {
 public:
  DataBytes(const mjModel& model, const mjData& data)
      : model_(&model),
        arena_(static_cast<const char*>(data.buffer), static_cast<const char*>(data.buffer) + data.nbuffer),
        counters_(Counters(data)) {}

  // The mjData arrays (MuJoCo's names) and counters that differ between
  // `data` and this copy, space separated; empty when it is unchanged.
  std::string ChangesIn(const mjData& data) const {
    std::string changed;
    if (data.nbuffer != static_cast<int>(arena_.size())) return "the arena's size";
    const mjModel* m = model_;
    const mjData* d = &data;
    MJDATA_POINTERS_PREAMBLE(m)
#define X(type, name, nr, nc) \
  changed += Compare(d->buffer, d->name, sizeof(type), static_cast<std::size_t>(m->nr) * (nc), #name);
    MJDATA_POINTERS
#undef X
    if (Counters(data) != counters_) changed += " counters";
    return changed.empty() ? changed : changed.substr(1);
  }

 private:
  // " name" when the `count` elements of `size` bytes at `array` (inside
  // `buffer`) differ from the copy. Contacts are compared without the
  // padding at the end of mjContact, which struct copies leave undefined.
  std::string Compare(const void* buffer, const void* array, std::size_t size, std::size_t count,
                      const char* name) const {
    const char* bytes = static_cast<const char*>(array);
    const std::size_t offset = static_cast<std::size_t>(bytes - static_cast<const char*>(buffer));
    const bool contact = std::string_view(name) == "contact";
    const std::size_t compared = contact ? offsetof(mjContact, efc_address) + sizeof(int) : size;
    for (std::size_t i = 0; i < count; ++i) {
      if (std::memcmp(arena_.data() + offset + i * size, bytes + i * size, compared) != 0)
        return std::string(" ") + name;
    }
    return "";
  }

  // Time, sizes of the contact and constraint sets, solver statistics and
  // warning counters: the scalars of mjData that steps and solves change.
  static std::vector<double> Counters(const mjData& data) {
    std::vector<double> counters = {data.time,
                                    static_cast<double>(data.ncon),
                                    static_cast<double>(data.ne),
                                    static_cast<double>(data.nf),
                                    static_cast<double>(data.nefc),
                                    static_cast<double>(data.solver_iter),
                                    static_cast<double>(data.solver_nnz)};
    for (const mjWarningStat& warning : data.warning) {
      counters.push_back(warning.number);
      counters.push_back(warning.lastinfo);
    }
    return counters;
  }

  const mjModel* model_;
  std::vector<char> arena_;
  std::vector<double> counters_;
};

}  // namespace roboflow::test_support
