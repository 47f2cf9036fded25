#include "scene_buffers.h"

namespace roboflow::world {
namespace {

using scenario::ObjectType;

// The robot's own contacts at most at once: pads and fingers on what it
// holds or pushes, the arms against furniture, the base on the floor.
constexpr int kRobotContacts = 100;
// A piece of furniture that can move (a cart) on the floor and against the
// robot; what stands on furniture counts as the object's.
constexpr int kFurnitureContacts = 16;

// Per kind, at least twice the most contacts one object was measured to
// make at once (ComposeTest.TwentyObjectsOnATableRunSixtySeconds,
// Pr2SceneTest.BusyTableFitsTheContactBuffers: ~15 an object on a busy
// table): a block or bottle resting, held by both pads and touching
// neighbours; an open box on its bottom with things against its walls; a
// paper cup standing on its wall edges (~30); three nested cups, each wall
// and lip segment touching the cup around it, filled the buffer at 64 a cup.
int ObjectContactsBound(ObjectType type) {
  switch (type) {
    case ObjectType::kCup:
      return 128;
    case ObjectType::kBox:
      return 24;
    case ObjectType::kMarker:
      return 8;
    case ObjectType::kBlock:
    case ObjectType::kBottle:
    case ObjectType::kMesh:
      return 16;
  }
  return 64;
}

}  // namespace

int SceneContactsBound(std::size_t furniture_count, std::span<const ObjectType> objects) {
  int contacts = kRobotContacts + kFurnitureContacts * static_cast<int>(furniture_count);
  for (const ObjectType type : objects) contacts += ObjectContactsBound(type);
  return contacts;
}

int SceneConstraintRows(int contacts, int robot_rows) { return 4 * contacts + robot_rows; }

}  // namespace roboflow::world
