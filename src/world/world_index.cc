#include "roboflow/world/world_index.h"

namespace roboflow::world {
namespace {

template <typename Entry>
const Entry* FindByName(const std::vector<Entry>& entries, std::string_view name) {
  for (const Entry& entry : entries) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace

const FurnitureEntry* WorldIndex::FindFurniture(std::string_view name) const {
  return FindByName(furniture, name);
}
const ObjectEntry* WorldIndex::FindObject(std::string_view name) const { return FindByName(objects, name); }
const DrawerEntry* WorldIndex::FindDrawer(std::string_view name) const { return FindByName(drawers, name); }
const MarkerEntry* WorldIndex::FindMarker(std::string_view name) const { return FindByName(markers, name); }
const LocationEntry* WorldIndex::FindLocation(std::string_view name) const {
  return FindByName(locations, name);
}
const CameraEntry* WorldIndex::FindCamera(std::string_view name) const { return FindByName(cameras, name); }
const SurfaceEntry* WorldIndex::FindSurface(std::string_view name) const {
  for (const SurfaceEntry& surface : surfaces) {
    if (surface.geometry.name == name) return &surface;
  }
  return nullptr;
}

FurnitureEntry IndexFurniture(const mjModel* m, const scenario::Furniture& furniture, bool reserved) {
  FurnitureEntry entry{furniture.name,
                       furniture.type(),
                       mj_name2id(m, mjOBJ_BODY, furniture.name.c_str()),
                       {furniture.pos[0], furniture.pos[1], furniture.yaw},
                       furniture.size,
                       reserved,
                       -1};
  if (entry.body_id >= 0) entry.mocap_id = m->body_mocapid[entry.body_id];
  return entry;
}

SurfaceEntry IndexSurface(const mjModel* m, const SurfaceGeometry& surface, const std::string& furniture,
                          bool reserved) {
  return {surface, furniture, mj_name2id(m, mjOBJ_BODY, surface.body.c_str()), reserved};
}

DrawerEntry IndexDrawer(const mjModel* m, const DrawerGeometry& drawer, const std::string& furniture,
                        int marker_id) {
  DrawerEntry entry;
  entry.name = drawer.name;
  entry.furniture = furniture;
  entry.part = drawer.name.substr(furniture.size() + 1);
  entry.body_id = mj_name2id(m, mjOBJ_BODY, drawer.name.c_str());
  entry.joint_id = mj_name2id(m, mjOBJ_JOINT, drawer.name.c_str());
  entry.qpos_adr = m->jnt_qposadr[entry.joint_id];
  entry.dof_adr = m->jnt_dofadr[entry.joint_id];
  entry.handle_site_id = mj_name2id(m, mjOBJ_SITE, drawer.handle_site.c_str());
  entry.travel = drawer.travel;
  entry.marker_id = marker_id;
  return entry;
}

ObjectEntry IndexObject(const mjModel* m, const scenario::Object& object, const ObjectGeometry& geometry) {
  ObjectEntry entry;
  entry.name = object.name;
  entry.type = object.type();
  entry.geometry = geometry;
  entry.body_id = mj_name2id(m, mjOBJ_BODY, entry.name.c_str());
  entry.fixed = object.fixed;
  if (object.fixed) {
    entry.mocap_id = m->body_mocapid[entry.body_id];
  } else {
    entry.joint_id = mj_name2id(m, mjOBJ_JOINT, entry.name.c_str());
    entry.qpos_adr = m->jnt_qposadr[entry.joint_id];
    entry.dof_adr = m->jnt_dofadr[entry.joint_id];
  }
  entry.color = object.color;
  return entry;
}

MarkerEntry IndexMarker(const mjModel* m, MarkerEntry marker) {
  marker.geom_id = mj_name2id(m, mjOBJ_GEOM, marker.name.c_str());
  marker.body_id = marker.geom_id >= 0 ? m->geom_bodyid[marker.geom_id] : -1;
  return marker;
}

CameraEntry IndexCamera(const mjModel* m, const scenario::Camera& camera) {
  return {camera.name, mj_name2id(m, mjOBJ_CAMERA, camera.name.c_str()), camera.pos, camera.lookat};
}

}  // namespace roboflow::world
