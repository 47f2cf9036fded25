#pragma once

#include <array>
#include <span>
#include <string>

#include "roboflow/world/builders.h"

// The one rule for where an object comes to rest when it is put somewhere:
// "on surface S at offset a, turned by yaw" or "bottom centre at p". The
// composer places the scenario's objects with it and `place`/`move` events
// teleport with it, so a scenario file and an event put an object at the same
// spot for the same request, and refuse the same spots. docs/world.md
// ("Placement") states the rule.
namespace roboflow::world {

// Touching is fine; only interpenetration deeper than this is an overlap.
inline constexpr double kOverlapTolerance = 0.001;
// Slack for "fits on the surface" and "fits inside a container".
inline constexpr double kFitTolerance = 1e-6;

// An upright oriented box in W: a footprint rectangle (centre, yaw, half
// extents) plus a z interval.
struct UprightBox {
  std::array<double, 2> center{};
  double yaw = 0.0;
  std::array<double, 2> half{};
  double z_low = 0.0;
  double z_high = 0.0;
};

// The box of an upright object whose bounding box (`size`) is centred at
// p_W and turned by yaw about +z.
UprightBox UprightBoxAt(const std::array<double, 3>& p_W, double yaw, const std::array<double, 3>& size);

// True when the two boxes interpenetrate by more than kOverlapTolerance.
bool BoxesOverlap(const UprightBox& a, const UprightBox& b);

// How far (m) a footprint of half extents `half`, centred at `at` and turned
// by `yaw` in the surface's frame, reaches past the surface's usable area;
// <= 0 when it fits.
double Overhang(const SurfaceGeometry& surface, const std::array<double, 2>& at, double yaw,
                const std::array<double, 2>& half);

// How exactly an occupant's bottom height is known. Objects the composer
// placed stand exactly where it computed them (two computations of one
// height agree to rounding). An object in a running world has sunk into
// whatever it rests on by the contacts' softness (0.22 mm for the 0.44 kg
// box of ChangesTest.MoveIntoAnOpenBoxRestsInside on a table top), so there
// "stands where the new object would stand" allows the 2 mm the composer
// already accepts as resting contact between items at the start.
inline constexpr double kComposedHeightTolerance = 1e-9;
inline constexpr double kSettledHeightTolerance = 0.002;

// An object already in the world that a placed object must not go into.
struct Occupant {
  std::string name;
  UprightBox box;  // around it
  // An open-top container (ObjectGeometry::container): its interior's x/y
  // extent and the inner floor's height above its bottom.
  bool container = false;
  std::array<double, 2> interior{};
  double inner_floor = 0.0;
  // Standing upright: only then can something stand inside it.
  bool upright = true;
  // kComposedHeightTolerance or kSettledHeightTolerance.
  double height_tolerance = kComposedHeightTolerance;
};

// Where an object is asked to rest.
struct PlacementRequest {
  std::array<double, 3> size{};  // the object's bounding box
  // With `surface`: the centre at `at` in the surface's frame X_WS (where
  // the surface is now: a drawer's moves with it), the bottom on its top,
  // turned by X_WS.yaw + yaw. Without: the bottom centre at bottom_W, turned
  // by yaw in W.
  const SurfaceGeometry* surface = nullptr;
  PlanarPose X_WS;
  std::array<double, 2> at{};
  std::array<double, 3> bottom_W{};
  double yaw = 0.0;
};

enum class PlacementStatus {
  kOk,
  kDoesNotFit,  // reaches past the surface's usable area (`overhang`)
  kBlocked,     // another object is in the way (`blocker`)
};

struct PlacementOutcome {
  PlacementStatus status = PlacementStatus::kOk;
  // When ok: the bounding box's centre and yaw in W, and what it stands on
  // (the surface, an open container it went into, "" on a bare position).
  std::array<double, 3> p_W{};
  double yaw_W = 0.0;
  std::string support;
  double overhang = 0.0;              // kDoesNotFit: m past the edge (or the walls)
  std::string blocker;                // kBlocked: the occupant in the way
  bool blocker_is_container = false;  // ... whose walls are in the way
  std::string inside;                 // ... when it is in the container the object went into
  bool ok() const { return status == PlacementStatus::kOk; }
};

// The rule. The object rests as requested, unless it reaches past the
// surface or overlaps an occupant; the one allowed overlap is an upright
// open container whose interior takes the object's footprint and that stands
// where the object would stand: then the object stands on the container's
// floor instead (the cup in the bin), and must not overlap what is already
// in there. `occupants` are looked at in order; without occupants only the
// surface is checked (an event's destination at composition time, when
// what will stand there later is unknown).
PlacementOutcome Rest(const PlacementRequest& request, std::span<const Occupant> occupants);

}  // namespace roboflow::world
