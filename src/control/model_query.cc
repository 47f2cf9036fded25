#include "roboflow/control/model_query.h"

#include <fmt/format.h>

namespace roboflow::control {

bool InSubtreeOf(const mjModel* model, int body, int root) {
  for (int b = body; b > 0; b = model->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

std::string GeomOwnerName(const mjModel* model, int geom) {
  const int body = model->geom_bodyid[geom];
  const char* body_name = body > 0 ? mj_id2name(model, mjOBJ_BODY, body) : nullptr;
  if (body_name != nullptr && *body_name != '\0') return body_name;
  const char* geom_name = mj_id2name(model, mjOBJ_GEOM, geom);
  if (geom_name != nullptr && *geom_name != '\0') return geom_name;
  return fmt::format("geom {}", geom);
}

}  // namespace roboflow::control
