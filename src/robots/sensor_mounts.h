#pragma once
// Sensors on links: a sensor type that can sit anywhere on a robot declares a
// `link` parameter; a declaration that names one gets its DeviceDeclaration::mount.
#include "robots/body_derivation.h"

namespace swarmsim::robots {

// Fills the mounts of body.model().sensors that name a link; errors go to
// `body`. After the body is derived.
void mountSensors(BodyDerivation& body);

}  // namespace swarmsim::robots
