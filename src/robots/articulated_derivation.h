#pragma once
// Deriving an articulated body (world::ArticulatedSpec) from a model's links
// and joints: what a URDF says, as PyBullet and Gazebo read it. Links joined
// by fixed joints merge into one rigid part; every revolute, continuous and
// prismatic joint becomes a joint with its limits; a root link named
// "world" fixes the model where it is added. docs/models.md, "Any robot".
#include <span>
#include <string>
#include <vector>

#include "robots/body_derivation.h"

namespace swarmsim::robots {

// Fills body.model().body.articulated (and the body's mass, footprint
// radius and height) and returns it to be completed (its wheels); nullptr
// after errors, which go to `body`.
world::ArticulatedSpec* deriveArticulated(BodyDerivation& body);

// The names in a space-separated list.
std::vector<std::string> jointNames(const std::string& list);

// The joint_motor and joint_state declarations' joints: each must be a
// movable joint of the articulated body, and a motor's must have an effort
// limit.
void checkJointDevices(BodyDerivation& body);

}  // namespace swarmsim::robots
