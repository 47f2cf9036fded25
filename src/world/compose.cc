#include "roboflow/world/compose.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "roboflow/core/files.h"
#include "roboflow/core/paths.h"
#include "roboflow/world/collision.h"
#include "roboflow/world/marker.h"
#include "roboflow/world/placement.h"
#include "scene_buffers.h"

namespace roboflow::world {
namespace {

using scenario::Furniture;
using scenario::FurnitureType;
using scenario::Object;
using scenario::ObjectType;
using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

constexpr const char* kRule = "world";
constexpr const char* kMainFile = "world.xml";
constexpr const char* kRobotFile = "pr2.xml";
// Deeper interpenetration than this at the initial state is a layout error.
constexpr double kStartPenetration = 0.002;

std::string Dimensions(const Vec3& size) {
  return fmt::format("{:.3g} x {:.3g} x {:.3g} m", size[0], size[1], size[2]);
}

// Camera axes for MuJoCo (x right, y up, looking along -z) from a position
// and a point to look at.
std::array<double, 6> LookAtAxes(const Vec3& eye, const Vec3& target) {
  Vec3 f{target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  const double norm = std::hypot(f[0], f[1], f[2]);
  for (double& v : f) v /= norm;
  // Straight down or up: take +y as "up" in the image instead of +z.
  const Vec3 up = std::abs(f[2]) > 0.999 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  Vec3 right{f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  const double right_norm = std::hypot(right[0], right[1], right[2]);
  for (double& v : right) v /= right_norm;
  const Vec3 image_up{right[1] * f[2] - right[2] * f[1], right[2] * f[0] - right[0] * f[2],
                      right[0] * f[1] - right[1] * f[0]};
  return {right[0], right[1], right[2], image_up[0], image_up[1], image_up[2]};
}

Element FromXml(const tinyxml2::XMLElement& source) {
  Element element(source.Name());
  for (const tinyxml2::XMLAttribute* a = source.FirstAttribute(); a != nullptr; a = a->Next()) {
    element.Set(a->Name(), std::string(a->Value()));
  }
  for (const tinyxml2::XMLElement* child = source.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    element.Add(FromXml(*child));
  }
  return element;
}

// ------------------------------------------------------------ sweep scales

// Numbers of an attribute the builders wrote (FormatNumber: shortest exact
// text, space separated).
std::vector<double> AttributeNumbers(const std::string& text) {
  std::vector<double> values;
  const char* at = text.data();
  const char* const end = at + text.size();
  while (at != end) {
    if (*at == ' ') {
      ++at;
      continue;
    }
    double value = 0.0;
    const auto [next, error] = std::from_chars(at, end, value);
    if (error != std::errc()) throw std::logic_error("not a number attribute: '" + text + "'");
    values.push_back(value);
    at = next;
  }
  return values;
}

std::string ScaledAttribute(const std::string& text, double scale) {
  std::string scaled;
  for (double value : AttributeNumbers(text)) {
    if (!scaled.empty()) scaled += ' ';
    scaled += FormatNumber(value * scale);
  }
  return scaled;
}

// A sweep's scales on one object's body and the bodies inside it: each
// colliding geom's friction (MuJoCo's default 1 0.005 0.0001 where a geom
// names none), each geom's mass or density (MuJoCo's default density 1000
// where it names neither) and each <inertial> mass. Decoration geoms carry
// mass 0, which stays 0.
void ScaleObjectPhysics(Element& body, double friction_scale, double mass_scale) {
  for (Element& child : body.children()) {
    if (child.tag() == "body") {
      ScaleObjectPhysics(child, friction_scale, mass_scale);
    } else if (child.tag() == "inertial") {
      if (const std::string* mass = child.Get("mass")) child.Set("mass", ScaledAttribute(*mass, mass_scale));
    } else if (child.tag() == "geom") {
      if (friction_scale != 1.0) {
        const std::string* contype = child.Get("contype");
        const std::string* conaffinity = child.Get("conaffinity");
        const bool collides = !(contype && *contype == "0" && conaffinity && *conaffinity == "0");
        if (const std::string* friction = child.Get("friction")) {
          child.Set("friction", ScaledAttribute(*friction, friction_scale));
        } else if (collides) {
          child.Set("friction", ScaledAttribute("1 0.005 0.0001", friction_scale));
        }
      }
      if (mass_scale != 1.0) {
        if (const std::string* mass = child.Get("mass")) {
          child.Set("mass", ScaledAttribute(*mass, mass_scale));
        } else if (const std::string* density = child.Get("density")) {
          child.Set("density", ScaledAttribute(*density, mass_scale));
        } else {
          child.Set("density", 1000.0 * mass_scale);
        }
      }
    }
  }
}

// Joints of pr2.xml that the initial state sets, in RobotInitialState order.
constexpr std::array<const char*, 7> kArmJoints = {
    "shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint", "elbow_flex_joint",
    "forearm_roll_joint", "wrist_flex_joint",    "wrist_roll_joint"};

// ------------------------------------------------------------ composer

struct PlacedObject {
  Object object;
  ObjectGeometry geometry;
  std::optional<TriangleMesh> mesh;
  Vec3 p_W{};
  double yaw = 0.0;
  std::string support;
  bool reserved = false;
};

struct PlacedFurniture {
  Furniture furniture;
  FurnitureGeometry geometry;
  bool reserved = false;
  Vec3 parking{};
};

class Composer {
 public:
  Composer(const scenario::Scenario& scenario, const ComposeOptions& options, core::DiagnosticSink& sink)
      : scenario_(scenario), options_(options), sink_(sink) {}

  std::optional<ComposedWorld> Run();

 private:
  void Error(const core::SourceLocation& where, std::string message) {
    sink_.Error(kRule, std::move(message), where.file.empty() ? FileLocation() : where);
  }
  core::SourceLocation FileLocation() const { return {scenario_.file.string(), 0, 0}; }

  bool ReadRobot();
  void CollectFurniture();
  void CollectMarkers();
  void CollectObjects();
  void CheckEvents();
  void CheckDrawerEvent(const scenario::SetDrawerAction& event);
  std::optional<PlacedObject> Describe(const Object& object);
  // Where an object rests for `placement`; reports errors at `where`.
  bool Place(PlacedObject& placed, const scenario::Placement& placement, double yaw,
             const core::SourceLocation& where, bool check_overlaps);
  const SurfaceGeometry* FindSurface(std::string_view name, bool* reserved) const;
  // How far the drawer of that name ("cabinet.drawer_N") is open at the
  // start; 0 for anything else.
  double InitialOpening(std::string_view drawer) const;
  bool NameIsFree(const std::string& name, const core::SourceLocation& where);

  Element BuildDocument();
  int ContactsBound() const;
  std::optional<ComposedWorld> Compile(Element document);
  // Items that start inside each other would be shot apart by the contact
  // solver in the first step: report them instead.
  bool CheckInitialContacts(const ComposedWorld& world);

  const scenario::Scenario& scenario_;
  const ComposeOptions& options_;
  core::DiagnosticSink& sink_;

  std::string robot_xml_;
  std::vector<Element> robot_globals_;  // <compiler>, <option>, <size>, <visual> of the robot model
  // Constraint rows the robot can need besides contacts: one per limit and
  // one per friction loss of each joint and tendon, six per equality.
  int robot_rows_ = 0;
  std::set<std::string, std::less<>> robot_names_;
  std::set<std::string, std::less<>> names_;
  std::vector<PlacedFurniture> furniture_;
  std::vector<PlacedObject> objects_;
  // Markers per cabinet, by drawer part ("drawer_<k>").
  std::map<std::string, std::map<std::string, MarkerPlacement>> markers_;
  std::vector<MarkerEntry> marker_entries_;
  BuildAssets assets_;
};

bool Composer::ReadRobot() {
  const std::filesystem::path path =
      options_.robot_model.empty() ? core::ModelPath("pr2/pr2.xml") : options_.robot_model;
  auto text = core::ReadFile(path);
  if (!text) {
    Error(FileLocation(), fmt::format("cannot read the robot model {}", path.string()));
    return false;
  }
  robot_xml_ = std::move(*text);
  tinyxml2::XMLDocument document;
  if (document.Parse(robot_xml_.c_str(), robot_xml_.size()) != tinyxml2::XML_SUCCESS ||
      document.RootElement() == nullptr) {
    Error(FileLocation(),
          fmt::format("the robot model {} is not XML: {}", path.string(), document.ErrorStr()));
    return false;
  }
  // The global settings, copied into a world without the robot so that its
  // physics stays the same (the composed world's own <size> follows them).
  for (const char* tag : {"compiler", "option", "size", "visual"}) {
    for (auto* e = document.RootElement()->FirstChildElement(tag); e != nullptr;
         e = e->NextSiblingElement(tag)) {
      robot_globals_.push_back(FromXml(*e));
    }
  }
  // Every name the robot uses; a scenario item with one of them would make
  // MuJoCo reject the composed model with a message about the robot.
  std::vector<const tinyxml2::XMLElement*> stack{document.RootElement()};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* element = stack.back();
    stack.pop_back();
    if (const char* name = element->Attribute("name")) robot_names_.insert(name);
    const std::string_view tag = element->Name();
    const tinyxml2::XMLElement* parent = element->Parent() ? element->Parent()->ToElement() : nullptr;
    const std::string_view parent_tag = parent != nullptr ? parent->Name() : "";
    if (tag == "joint" || tag == "freejoint" ||
        (parent_tag == "tendon" && (tag == "fixed" || tag == "spatial")))
      robot_rows_ += 2;
    if (parent_tag == "equality") robot_rows_ += 6;
    for (auto* child = element->FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
      stack.push_back(child);
    }
  }
  return true;
}

bool Composer::NameIsFree(const std::string& name, const core::SourceLocation& where) {
  if (robot_names_.count(name) != 0 || name == "floor" || name == "world") {
    Error(where,
          fmt::format("the name '{}' is taken by the robot model or the world; rename the item", name));
    return false;
  }
  if (!names_.insert(name).second) {
    Error(where, fmt::format("the name '{}' is used twice in the world", name));
    return false;
  }
  return true;
}

void Composer::CollectFurniture() {
  for (const Furniture& furniture : scenario_.furniture) {
    if (!NameIsFree(furniture.name, furniture.location)) continue;
    furniture_.push_back({furniture, DescribeFurniture(furniture), false, {}});
    // Drawers open at the start: within their slides.
    if (const auto* cabinet = std::get_if<scenario::CabinetSpec>(&furniture.spec)) {
      const FurnitureGeometry& geometry = furniture_.back().geometry;
      for (size_t k = 0; k < cabinet->openings.size() && k < geometry.drawers.size(); ++k) {
        if (cabinet->openings[k] > geometry.drawers[k].travel + 1e-9) {
          Error(furniture.location, fmt::format("{} opens at most {:.3f} m, not {}", geometry.drawers[k].name,
                                                geometry.drawers[k].travel, cabinet->openings[k]));
        }
      }
    }
  }
  int parked = 0;
  for (const scenario::Event& event : scenario_.events) {
    const auto* place = std::get_if<scenario::PlaceAction>(&event.action);
    if (place == nullptr) continue;
    const auto* furniture = std::get_if<Furniture>(&place->item);
    if (furniture == nullptr) continue;
    if (!NameIsFree(furniture->name, furniture->location)) continue;
    const Vec3 parking{kParkingX + 6.0 * parked++, kParkingY + 4 * kParkingSpacing, 0.0};
    furniture_.push_back({*furniture, DescribeFurniture(*furniture), true, parking});
  }
}

double Composer::InitialOpening(std::string_view drawer) const {
  for (const PlacedFurniture& furniture : furniture_) {
    const auto* cabinet = std::get_if<scenario::CabinetSpec>(&furniture.furniture.spec);
    if (cabinet == nullptr) continue;
    for (size_t k = 0; k < furniture.geometry.drawers.size() && k < cabinet->openings.size(); ++k) {
      if (furniture.geometry.drawers[k].name == drawer) return cabinet->openings[k];
    }
  }
  return 0.0;
}

const SurfaceGeometry* Composer::FindSurface(std::string_view name, bool* reserved) const {
  for (const PlacedFurniture& furniture : furniture_) {
    for (const SurfaceGeometry& surface : furniture.geometry.surfaces) {
      if (surface.name == name) {
        if (reserved != nullptr) *reserved = furniture.reserved;
        return &surface;
      }
    }
  }
  return nullptr;
}

void Composer::CollectMarkers() {
  std::set<int> used_ids;
  auto marker_objects = [&](auto&& visit) {
    for (const Object& object : scenario_.objects) {
      if (object.type() == ObjectType::kMarker) visit(object, false);
    }
    for (const scenario::Event& event : scenario_.events) {
      const auto* place = std::get_if<scenario::PlaceAction>(&event.action);
      if (place == nullptr) continue;
      if (const auto* object = std::get_if<Object>(&place->item);
          object && object->type() == ObjectType::kMarker) {
        visit(*object, true);
      }
    }
  };
  std::map<int, std::string> id_owner;
  marker_objects([&](const Object& object, bool) {
    const auto& marker = std::get<scenario::MarkerSpec>(object.spec);
    if (marker.id < 0 || marker.id >= kMarkerIdCount) {
      Error(object.location, fmt::format("marker '{}' has id {}, outside 0..{} of the {} dictionary",
                                         object.name, marker.id, kMarkerIdCount - 1, kMarkerDictionaryName));
      return;
    }
    if (auto [it, inserted] = id_owner.emplace(marker.id, object.name); !inserted) {
      Error(object.location,
            fmt::format("marker '{}' has id {}, the id of marker '{}': perception could not tell "
                        "them apart",
                        object.name, marker.id, it->second));
    }
    used_ids.insert(marker.id);
  });
  marker_objects([&](const Object& object, bool reserved) {
    const auto* attached = std::get_if<scenario::Attached>(&object.placement);
    if (attached == nullptr) return;  // a free marker card: an object
    if (reserved) {
      Error(object.location,
            fmt::format("marker '{}' is attached to furniture; a place event can only bring free "
                        "objects (markers on furniture exist from the start)",
                        object.name));
      return;
    }
    const auto& spec = std::get<scenario::MarkerSpec>(object.spec);
    const PlacedFurniture* target = nullptr;
    for (const PlacedFurniture& furniture : furniture_) {
      if (furniture.furniture.name == attached->furniture) target = &furniture;
    }
    const std::string where = attached->furniture + "." + attached->part;
    if (target == nullptr) {
      Error(attached->location, fmt::format("marker '{}' is attached to '{}', which is not a furniture item",
                                            object.name, attached->furniture));
      return;
    }
    if (!NameIsFree(object.name, object.location)) return;
    const DrawerGeometry* drawer = nullptr;
    for (const DrawerGeometry& candidate : target->geometry.drawers) {
      if (candidate.name == where) drawer = &candidate;
    }
    if (drawer == nullptr) {
      Error(attached->location, fmt::format("marker '{}' is attached to '{}': '{}' has no part '{}'",
                                            object.name, where, attached->furniture, attached->part));
      return;
    }
    // Above the handle, in the upper 45 % of the drawer front.
    const double max_side =
        std::min(0.45 * DrawerFrontHeight(target->furniture), target->furniture.size[1] - 0.06);
    const double side = MarkerTextureSide(spec.size);
    if (side > max_side + kFitTolerance) {
      Error(object.location,
            fmt::format(
                "marker '{}' of size {:.3g} m needs a {:.3g} m square with its white margin, but '{}' has "
                "room for {:.3g} m",
                object.name, spec.size, side, where, std::max(0.0, max_side)));
      return;
    }
    auto& parts = markers_[attached->furniture];
    if (parts.count(attached->part) != 0) {
      Error(object.location,
            fmt::format("marker '{}' is the second marker on '{}'; one marker per part", object.name, where));
      return;
    }
    parts[attached->part] = {object.name, spec.id, spec.size};
    marker_entries_.push_back({object.name, spec.id, spec.size, where, -1, -1});
  });
  // Every drawer front carries a marker, so that perception can find and tell
  // drawers apart: drawers without one get the lowest ids no marker uses.
  int next_id = 0;
  for (const PlacedFurniture& furniture : furniture_) {
    for (const DrawerGeometry& drawer : furniture.geometry.drawers) {
      const std::string part = drawer.name.substr(furniture.furniture.name.size() + 1);
      auto& parts = markers_[furniture.furniture.name];
      if (parts.count(part) != 0) continue;
      while (used_ids.count(next_id) != 0) ++next_id;
      if (next_id >= kMarkerIdCount) {
        Error(furniture.furniture.location,
              fmt::format("no {} id left for the front of '{}'", kMarkerDictionaryName, drawer.name));
        break;
      }
      used_ids.insert(next_id);
      const double front = DrawerFrontHeight(furniture.furniture);
      const double size =
          std::min(kDefaultDrawerMarkerSize, 0.45 * front * kMarkerCells / kMarkerTextureCells);
      const std::string name = drawer.name + ".marker";
      parts[part] = {name, next_id, size};
      marker_entries_.push_back({name, next_id, size, drawer.name, -1, -1});
    }
  }
}

std::optional<PlacedObject> Composer::Describe(const Object& object) {
  PlacedObject placed;
  placed.object = object;
  if (const auto* mesh_spec = std::get_if<scenario::MeshSpec>(&object.spec)) {
    try {
      placed.mesh = ImportMeshFile(mesh_spec->file, mesh_spec->scale);
      // Compile the mesh alone first: MuJoCo's complaints about a mesh (no
      // volume, too many faces) then point at the scenario item.
      const std::string xml =
          "<mujoco><asset><mesh name=\"m\" file=\"m.stl\"/></asset><worldbody><body><freejoint/>"
          "<geom type=\"mesh\" mesh=\"m\"/></body></worldbody></mujoco>";
      core::LoadModelFromXml(xml, {{"m.stl", placed.mesh->ToBinaryStl()}}, "mesh_check.xml");
    } catch (const MeshError& error) {
      Error(object.location, fmt::format("mesh object '{}': {}", object.name, error.what()));
      return std::nullopt;
    } catch (const core::MujocoError& error) {
      Error(object.location, fmt::format("mesh object '{}' ({}) does not load into MuJoCo: {}", object.name,
                                         mesh_spec->file.string(), error.what()));
      return std::nullopt;
    }
    placed.geometry = DescribeObject(object, &*placed.mesh);
  } else {
    placed.geometry = DescribeObject(object, nullptr);
  }
  return placed;
}

bool Composer::Place(PlacedObject& placed, const scenario::Placement& placement, double yaw,
                     const core::SourceLocation& where, bool check_overlaps) {
  const Vec3& size = placed.geometry.size;
  PlacementRequest request;
  request.size = size;
  request.yaw = yaw;
  const scenario::OnSurface* on = std::get_if<scenario::OnSurface>(&placement);
  if (on != nullptr) {
    const core::SourceLocation& at_where = on->location.file.empty() ? where : on->location;
    bool reserved = false;
    const SurfaceGeometry* surface = FindSurface(on->surface, &reserved);
    if (surface == nullptr) {
      std::string known;
      for (const PlacedFurniture& furniture : furniture_) {
        for (const SurfaceGeometry& s : furniture.geometry.surfaces)
          known += (known.empty() ? "" : ", ") + s.name;
      }
      Error(at_where, fmt::format("'{}' is on unknown surface '{}' (surfaces: {})", placed.object.name,
                                  on->surface, known.empty() ? "none" : known));
      return false;
    }
    if (reserved && !placed.reserved) {
      Error(at_where, fmt::format("'{}' is on '{}', which only arrives with a place event",
                                  placed.object.name, on->surface));
      return false;
    }
    request.surface = surface;
    request.X_WS = surface->frame;
    // A drawer's surface frame is the closed drawer's; it opens along the
    // cabinet's +x.
    const double opening = InitialOpening(surface->name);
    request.X_WS.x += opening * std::cos(request.X_WS.yaw);
    request.X_WS.y += opening * std::sin(request.X_WS.yaw);
    request.at = on->at;
  } else if (const auto* at = std::get_if<scenario::AtPosition>(&placement)) {
    request.bottom_W = at->pos;
  } else {
    Error(where, fmt::format("'{}' is attached to furniture; only markers can be", placed.object.name));
    return false;
  }
  // Against the objects already on stage; an event's destination is only
  // checked against its surface (what stands there when it fires is unknown).
  std::vector<Occupant> occupants;
  if (check_overlaps) {
    for (const PlacedObject& other : objects_) {
      if (other.reserved) continue;
      Occupant occupant;
      occupant.name = other.object.name;
      occupant.box = UprightBoxAt(other.p_W, other.yaw, other.geometry.size);
      occupant.container = other.geometry.container;
      occupant.interior = other.geometry.interior;
      occupant.inner_floor = other.geometry.inner_floor;
      occupants.push_back(std::move(occupant));
    }
  }
  const PlacementOutcome outcome = Rest(request, occupants);
  switch (outcome.status) {
    case PlacementStatus::kOk:
      placed.p_W = outcome.p_W;
      placed.yaw = outcome.yaw_W;
      placed.support = outcome.support;
      return true;
    case PlacementStatus::kDoesNotFit:
      Error(on->location.file.empty() ? where : on->location,
            fmt::format(
                "'{}' ({}) does not fit on '{}' at [{:.3g}, {:.3g}]: it reaches {:.3g} m past the {} of the "
                "surface ({:.3g} x {:.3g} m)",
                placed.object.name, Dimensions(size), on->surface, on->at[0], on->at[1], outcome.overhang,
                request.surface->enclosed ? "inside walls" : "edge", 2 * request.surface->half[0],
                2 * request.surface->half[1]));
      return false;
    case PlacementStatus::kBlocked:
      if (!outcome.inside.empty()) {
        Error(where, fmt::format("'{}' overlaps '{}' inside '{}'", placed.object.name, outcome.blocker,
                                 outcome.inside));
      } else {
        Error(where, fmt::format("'{}' overlaps '{}'{}", placed.object.name, outcome.blocker,
                                 outcome.blocker_is_container
                                     ? " (it would have to fit inside its walls to stand in it)"
                                     : ""));
      }
      return false;
  }
  return false;
}

void Composer::CollectObjects() {
  for (const Object& object : scenario_.objects) {
    if (std::holds_alternative<scenario::Attached>(object.placement)) {
      if (object.type() != ObjectType::kMarker) {
        Error(object.location,
              fmt::format("'{}' is attached to furniture; only markers can be", object.name));
      }
      continue;  // markers on furniture are part of the furniture
    }
    if (!NameIsFree(object.name, object.location)) continue;
    auto placed = Describe(object);
    if (!placed) continue;
    if (!Place(*placed, object.placement, object.yaw, object.location, true)) continue;
    objects_.push_back(std::move(*placed));
  }
  int parked = 0;
  for (const scenario::Event& event : scenario_.events) {
    const auto* place = std::get_if<scenario::PlaceAction>(&event.action);
    if (place == nullptr) continue;
    const auto* object = std::get_if<Object>(&place->item);
    if (object == nullptr || std::holds_alternative<scenario::Attached>(object->placement)) continue;
    if (!NameIsFree(object->name, object->location)) continue;
    auto placed = Describe(*object);
    if (!placed) continue;
    placed->reserved = true;
    // Check the event's destination now: a bad one is an input error, not a
    // surprise in the middle of a run.
    if (!Place(*placed, object->placement, object->yaw, object->location, false)) continue;
    placed->p_W = {kParkingX + kParkingSpacing * parked++, kParkingY, placed->geometry.size[2] / 2};
    placed->yaw = 0.0;
    placed->support.clear();
    objects_.push_back(std::move(*placed));
  }
}

void Composer::CheckEvents() {
  for (const scenario::Event& event : scenario_.events) {
    if (const auto* drawer = std::get_if<scenario::SetDrawerAction>(&event.action)) {
      CheckDrawerEvent(*drawer);
      continue;
    }
    const auto* move = std::get_if<scenario::MoveAction>(&event.action);
    if (move == nullptr) continue;
    const core::SourceLocation& where =
        move->object_location.file.empty() ? event.location : move->object_location;
    const PlacedObject* target = nullptr;
    for (const PlacedObject& object : objects_) {
      if (object.object.name == move->object) target = &object;
    }
    if (target == nullptr) {
      Error(where, fmt::format("move event names '{}', which is not an object of the world", move->object));
      continue;
    }
    PlacedObject copy = *target;
    copy.reserved = true;  // may go to surfaces of furniture placed by earlier events
    Place(copy, move->placement, move->yaw, event.location, false);
  }
}

// A drawer event's opening is within the slide (the parser has checked that
// the drawer exists).
void Composer::CheckDrawerEvent(const scenario::SetDrawerAction& event) {
  const std::string name = event.furniture + "." + event.part;
  for (const PlacedFurniture& furniture : furniture_) {
    for (const DrawerGeometry& drawer : furniture.geometry.drawers) {
      if (drawer.name != name) continue;
      if (event.opening > drawer.travel + 1e-9) {
        Error(event.drawer_location,
              fmt::format("{} opens at most {:.3f} m, not {}", name, drawer.travel, event.opening));
      }
      return;
    }
  }
  Error(event.drawer_location,
        fmt::format("set_drawer names '{}', which is not a drawer of the world", name));
}

int Composer::ContactsBound() const {
  std::vector<ObjectType> types;
  for (const PlacedObject& object : objects_) types.push_back(object.object.type());
  return world::SceneContactsBound(furniture_.size(), types);
}

Element Composer::BuildDocument() {
  Element root("mujoco");
  root.Set("model", scenario_.name.empty() ? "roboflow_world" : scenario_.name);
  if (options_.include_robot) {
    root.Add("include").Set("file", kRobotFile);
  } else {
    for (const Element& global : robot_globals_) root.Add(global);
  }

  // Contact and constraint buffers sized to this scene (scene_buffers.h).
  const int contacts = ContactsBound();
  root.Add("size").Set("nconmax", contacts).Set("njmax", SceneConstraintRows(contacts, robot_rows_));

  // The stage's extent (without the parking lot): MuJoCo derives clip planes
  // and the free camera from <statistic>, which the far parking spots would
  // otherwise blow up.
  double low_x = scenario_.robot.base[0] - 0.5, high_x = scenario_.robot.base[0] + 0.5;
  double low_y = scenario_.robot.base[1] - 0.5, high_y = scenario_.robot.base[1] + 0.5;
  auto extend = [&](double x, double y) {
    low_x = std::min(low_x, x);
    high_x = std::max(high_x, x);
    low_y = std::min(low_y, y);
    high_y = std::max(high_y, y);
  };
  for (const PlacedFurniture& furniture : furniture_) {
    const auto& f = furniture.furniture;
    const double reach = std::hypot(f.size[0], f.size[1]) / 2;
    extend(f.pos[0] - reach, f.pos[1] - reach);
    extend(f.pos[0] + reach, f.pos[1] + reach);
  }
  for (const PlacedObject& object : objects_) {
    if (!object.reserved) extend(object.p_W[0], object.p_W[1]);
  }
  for (const scenario::Location& location : scenario_.locations) extend(location.pose[0], location.pose[1]);
  const double center_x = (low_x + high_x) / 2, center_y = (low_y + high_y) / 2;
  const double extent = std::max(2.0, std::hypot(high_x - low_x, high_y - low_y, 1.5));
  root.Add("statistic").Set("center", {center_x, center_y, 0.6}).Set("extent", extent);

  Element& asset = root.Add("asset");
  // A sky for pictures: without one everything above the horizon is black,
  // and the head camera looking level sees mostly that. It has no depth
  // (perception sees no surface there) and lights nothing; 32 pixels a face
  // are enough for a smooth gradient and cost 18 KB.
  asset.Add("texture")
      .Set("name", "sky")
      .Set("type", "skybox")
      .Set("builtin", "gradient")
      .Set("rgb1", "0.44 0.58 0.76")
      .Set("rgb2", "0.86 0.87 0.88")
      .Set("width", 32)
      .Set("height", 192);
  asset.Add("texture")
      .Set("name", "floor_grid")
      .Set("type", "2d")
      .Set("builtin", "checker")
      .Set("rgb1", "0.32 0.34 0.36")
      .Set("rgb2", "0.26 0.28 0.3")
      .Set("width", 256)
      .Set("height", 256);
  // The floor reaches 8 m past the stage: the head camera looking straight
  // ahead (tilt 0, 22 degrees below the horizon at the frame's bottom edge)
  // first meets the floor 3.3 m away, and a floor ending sooner leaves its
  // whole image black.
  constexpr double kFloorMargin = 8.0;  // m
  const double floor_half_x = (high_x - low_x) / 2 + kFloorMargin;
  const double floor_half_y = (high_y - low_y) / 2 + kFloorMargin;
  asset.Add("material")
      .Set("name", "floor")
      .Set("texture", "floor_grid")
      .Set("texrepeat", {std::round(floor_half_x), std::round(floor_half_y)})
      .Set("reflectance", 0.0);

  Element& world = root.Add("worldbody");
  world.Add("light")
      .Set("name", "sun")
      .Set("directional", "true")
      .Set("pos", {center_x, center_y, 5.0})
      .Set("dir", {0.3, 0.2, -1.0})
      .Set("diffuse", {0.6, 0.6, 0.6})
      .Set("specular", {0.1, 0.1, 0.1});
  world.Add("light")
      .Set("name", "fill")
      .Set("directional", "true")
      .Set("castshadow", "false")
      .Set("pos", {center_x, center_y, 5.0})
      .Set("dir", {-0.4, -0.3, -1.0})
      .Set("diffuse", {0.3, 0.3, 0.3})
      .Set("specular", {0.0, 0.0, 0.0});
  world.Add("geom")
      .Set("name", "floor")
      .Set("type", "plane")
      .Set("pos", {center_x, center_y, 0.0})
      .Set("size", {floor_half_x, floor_half_y, 0.05})
      .Set("material", "floor")
      .Set("contype", 1)
      .Set("conaffinity", 1)
      .Set("condim", 3)
      .Set("friction", {kFurnitureFriction, 0.005, 0.0001});

  for (const PlacedFurniture& furniture : furniture_) {
    FurnitureBuildOptions build;
    if (auto it = markers_.find(furniture.furniture.name); it != markers_.end()) build.markers = it->second;
    build.mocap = furniture.reserved;
    build.p_W = furniture.parking;
    world.Add(BuildFurnitureBody(furniture.furniture, build, assets_));
  }
  for (const PlacedObject& object : objects_) {
    if (const auto* marker = std::get_if<scenario::MarkerSpec>(&object.object.spec)) {
      marker_entries_.push_back({object.object.name, marker->id, marker->size, "", -1, -1});
    }
    Element body = BuildObjectBody(object.object, object.mesh ? &*object.mesh : nullptr, object.p_W,
                                   object.yaw, assets_);
    if (options_.friction_scale != 1.0 || options_.mass_scale != 1.0)
      ScaleObjectPhysics(body, options_.friction_scale, options_.mass_scale);
    world.Add(std::move(body));
  }
  for (const scenario::Camera& camera : scenario_.cameras) {
    if (!NameIsFree(camera.name, camera.location)) continue;
    if (std::hypot(camera.lookat[0] - camera.pos[0], camera.lookat[1] - camera.pos[1],
                   camera.lookat[2] - camera.pos[2]) < 1e-6) {
      Error(camera.location, fmt::format("camera '{}' looks at its own position", camera.name));
      continue;
    }
    world.Add("camera")
        .Set("name", camera.name)
        .Set("pos", camera.pos)
        .Set("xyaxes", LookAtAxes(camera.pos, camera.lookat))
        .Set("fovy", 45.0);
  }

  for (Element& child : assets_.asset.children()) asset.Add(child);
  if (!assets_.excludes.empty()) {
    Element& contact = root.Add("contact");
    for (const auto& [a, b] : assets_.excludes) contact.Add("exclude").Set("body1", a).Set("body2", b);
  }
  return root;
}

std::optional<ComposedWorld> Composer::Compile(Element document) {
  ComposedWorld world;
  world.name = scenario_.name;
  world.mjcf =
      "<!-- Composed by roboflow from " + scenario_.file.filename().string() + " -->\n" + document.ToXml();
  if (options_.include_robot) world.files.push_back({kRobotFile, robot_xml_});
  for (core::VirtualFile& file : assets_.files) world.files.push_back(std::move(file));
  try {
    world.model = core::LoadModelFromXml(world.mjcf, world.files, kMainFile);
  } catch (const core::MujocoError& error) {
    Error(FileLocation(), fmt::format("the composed world does not compile: {}", error.what()));
    return std::nullopt;
  }
  mjModel* m = world.model.get();
  WorldIndex& index = world.index;

  for (const PlacedFurniture& placed : furniture_) {
    const Furniture& f = placed.furniture;
    index.furniture.push_back(IndexFurniture(m, f, placed.reserved));
    for (const SurfaceGeometry& surface : placed.geometry.surfaces) {
      index.surfaces.push_back(IndexSurface(m, surface, f.name, placed.reserved));
    }
    for (const DrawerGeometry& drawer : placed.geometry.drawers) {
      int marker_id = -1;
      if (auto it = markers_.find(f.name); it != markers_.end()) {
        if (auto part = it->second.find(drawer.name.substr(f.name.size() + 1)); part != it->second.end()) {
          marker_id = part->second.id;
        }
      }
      index.drawers.push_back(IndexDrawer(m, drawer, f.name, marker_id));
    }
  }
  for (const PlacedObject& placed : objects_) {
    ObjectEntry entry = IndexObject(m, placed.object, placed.geometry);
    entry.reserved = placed.reserved;
    entry.p_W = placed.p_W;
    entry.yaw = placed.yaw;
    entry.support = placed.support;
    index.objects.push_back(std::move(entry));
  }
  for (const MarkerEntry& marker : marker_entries_) index.markers.push_back(IndexMarker(m, marker));
  for (const scenario::Location& location : scenario_.locations) {
    index.locations.push_back({location.name, {location.pose[0], location.pose[1], location.pose[2]}});
  }
  for (const scenario::Camera& camera : scenario_.cameras) index.cameras.push_back(IndexCamera(m, camera));

  world.initial_ctrl.assign(static_cast<size_t>(m->nu), 0.0);
  world.initial_qpos.assign(m->qpos0, m->qpos0 + m->nq);
  for (const DrawerEntry& drawer : index.drawers) {
    if (drawer.qpos_adr >= 0)
      world.initial_qpos[static_cast<size_t>(drawer.qpos_adr)] = InitialOpening(drawer.name);
  }
  if (options_.include_robot) {
    RobotInitialState robot;
    robot.base = scenario_.robot.base;
    robot.torso = scenario_.robot.torso;
    robot.head_pan = scenario_.robot.head_pan;
    robot.head_tilt = scenario_.robot.head_tilt;
    const auto arms = scenario::ArmJointPositions(scenario_.robot.arms);
    robot.left = arms[0];
    robot.right = arms[1];
    const auto* preset = std::get_if<scenario::ArmPreset>(&scenario_.robot.arms);
    robot.gripper_gap = preset != nullptr && *preset == scenario::ArmPreset::kTucked ? 0.0 : 0.09;

    std::vector<std::pair<std::string, double>> joints = {
        {"base_x", robot.base[0]},          {"base_y", robot.base[1]},
        {"base_yaw", robot.base[2]},        {"torso_lift_joint", robot.torso},
        {"head_pan_joint", robot.head_pan}, {"head_tilt_joint", robot.head_tilt}};
    for (size_t i = 0; i < kArmJoints.size(); ++i) {
      joints.emplace_back(std::string("l_") + kArmJoints[i], robot.left[i]);
      joints.emplace_back(std::string("r_") + kArmJoints[i], robot.right[i]);
    }
    for (const char* side : {"l", "r"}) {
      for (const char* finger : {"l", "r"}) {
        joints.emplace_back(fmt::format("{}_gripper_{}_finger_joint", side, finger), robot.gripper_gap / 2);
      }
    }
    for (const auto& [name, value] : joints) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (joint < 0) {
        Error(FileLocation(), fmt::format("the robot model has no joint '{}'", name));
        return std::nullopt;
      }
      // Not into qpos0: MuJoCo measures hinge and slide positions from
      // qpos0, so changing it would move the joints' zero instead.
      world.initial_qpos[static_cast<size_t>(m->jnt_qposadr[joint])] = value;
      // Position servos with the joint's name hold it there (the base's
      // velocity servos keep ctrl 0).
      const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      if (actuator >= 0 && m->actuator_biastype[actuator] == mjBIAS_AFFINE &&
          m->actuator_biasprm[actuator * mjNBIAS + 1] != 0) {
        world.initial_ctrl[static_cast<size_t>(actuator)] = value;
      }
    }
    for (const char* gripper : {"l_gripper", "r_gripper"}) {
      const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, gripper);
      if (actuator >= 0) world.initial_ctrl[static_cast<size_t>(actuator)] = robot.gripper_gap;
    }
    world.robot = robot;
    const int root = mj_name2id(m, mjOBJ_BODY, "base_footprint");
    for (int b = 1; b < m->nbody; ++b) {
      if (root >= 0 && m->body_rootid[b] == root) ++world.robot_body_count;
    }
  }
  if (!CheckInitialContacts(world)) return std::nullopt;
  return world;
}

bool Composer::CheckInitialContacts(const ComposedWorld& world) {
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  ResetToInitialState(world, data.get());
  // Which scenario item each root body stands for.
  struct Item {
    std::string label;
    core::SourceLocation location;
  };
  std::map<int, Item> items;
  const int robot_root = mj_name2id(m, mjOBJ_BODY, "base_footprint");
  if (robot_root >= 0) items[robot_root] = {"the robot", scenario_.robot.location};
  for (const PlacedFurniture& furniture : furniture_) {
    const int body = mj_name2id(m, mjOBJ_BODY, furniture.furniture.name.c_str());
    items[body] = {"'" + furniture.furniture.name + "'", furniture.furniture.location};
  }
  for (const PlacedObject& object : objects_) {
    const int body = mj_name2id(m, mjOBJ_BODY, object.object.name.c_str());
    items[body] = {"'" + object.object.name + "'", object.object.location};
  }
  std::set<std::pair<int, int>> reported;
  bool ok = true;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& contact = data->contact[i];
    if (contact.dist > -kStartPenetration) continue;
    int root1 = m->body_rootid[m->geom_bodyid[contact.geom1]];
    int root2 = m->body_rootid[m->geom_bodyid[contact.geom2]];
    if (root1 == root2) continue;  // the robot's own parts: the robot model's business
    // Report at the item that moves (robot, then object), not the furniture.
    if (root2 == robot_root || (root1 != robot_root && root1 < root2)) std::swap(root1, root2);
    if (!reported.insert({root1, root2}).second) continue;
    const Item& first = items[root1];
    const Item& second = items[root2];
    const int geom = m->body_rootid[m->geom_bodyid[contact.geom1]] == root1 ? contact.geom1 : contact.geom2;
    const char* part = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
    Error(first.location,
          fmt::format("{} starts {:.0f} mm inside {}{}: move one of them", first.label, -contact.dist * 1000,
                      second.label, root1 == robot_root && part ? fmt::format(" (at {})", part) : ""));
    ok = false;
  }
  return ok;
}

std::optional<ComposedWorld> Composer::Run() {
  if (!(options_.friction_scale >= 0.0 && std::isfinite(options_.friction_scale)) ||
      !(options_.mass_scale > 0.0 && std::isfinite(options_.mass_scale))) {
    Error(FileLocation(), fmt::format("friction scale {} and mass scale {}: need friction >= 0 and mass > 0, "
                                      "both finite",
                                      options_.friction_scale, options_.mass_scale));
    return std::nullopt;
  }
  if (!ReadRobot()) return std::nullopt;
  CollectFurniture();
  CollectMarkers();
  CollectObjects();
  CheckEvents();
  Element document = BuildDocument();
  if (sink_.has_errors()) return std::nullopt;
  return Compile(std::move(document));
}

}  // namespace

ComposeResult ComposeWorld(const scenario::Scenario& scenario, const ComposeOptions& options) {
  InstallCollisionFixes();
  ComposeResult result;
  try {
    Composer composer(scenario, options, result.diagnostics);
    result.world = composer.Run();
  } catch (const std::exception& error) {
    result.diagnostics.Error(kRule, fmt::format("internal error while composing the world: {}", error.what()),
                             {scenario.file.string(), 0, 0});
    result.world.reset();
  }
  if (result.diagnostics.has_errors()) result.world.reset();
  return result;
}

}  // namespace roboflow::world
