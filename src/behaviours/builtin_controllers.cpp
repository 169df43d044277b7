#include "behaviours/builtin_controllers.h"

#include "behaviours/assembly_phototaxis.h"
#include "behaviours/delivery_line.h"
#include "behaviours/eyebot_ceiling.h"
#include "behaviours/handbot_climb.h"
#include "behaviours/handbot_transport.h"
#include "behaviours/harvester_storer.h"
#include "behaviours/joint_poses.h"
#include "behaviours/ratio_forager.h"
#include "behaviours/shelf_marker.h"
#include "control/controller.h"

namespace swarmsim::behaviours {

const ControllerRegistry& builtinControllers() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    // One line per controller: r.add<Type, Params>(name, description, schema).
    r.add<HarvesterStorer, HarvesterStorerParams>("harvester_storer", "foraging harvester/storer, threshold switching", HarvesterStorerParams::schema());
    r.add<AssemblyPhototaxis, AssemblyPhototaxisParams>("assembly_phototaxis", "foot-bots pair up by gripping and go to the light as one", AssemblyPhototaxisParams::schema());
    r.add<EyebotCeiling, EyebotCeilingParams>("eyebot_ceiling", "eye-bot: take off, fly forward, hang from the ceiling, come down", EyebotCeilingParams::schema());
    r.add<HandbotClimb, HandbotClimbParams>("handbot_climb", "hand-bot: climb a shelf on its rope, take an object, bring it down", HandbotClimbParams::schema());
    r.add<HandbotCarrier, HandbotCarrierParams>("handbot_carrier", "foot-bot: grip a hand-bot's ring with others and carry it to the light", HandbotCarrierParams::schema());
    r.add<RatioForager, RatioForagerParams>("ratio_forager", "E5: forage blue or red prey, switching to keep a target ratio of deliveries", RatioForagerParams::schema());
    r.add<HandbotCollector, HandbotCollectorParams>("handbot_collector", "E6 hand-bot: climb, take an object, wait for porters, ride, put it down where they let go", HandbotCollectorParams::schema());
    r.add<HandbotPorter, HandbotPorterParams>("handbot_porter", "E6 foot-bot: grip a lit hand-bot's ring with the team, carry it to the storage under the light", HandbotPorterParams::schema());
    r.add<EyebotShelfMarker, EyebotShelfMarkerParams>("eyebot_shelf_marker", "E6 eye-bot: find a shelf of an unclaimed type, hang from the ceiling before it, broadcast its type", EyebotShelfMarkerParams::schema());
    r.add<Idle, Idle::Params>("idle", "commands nothing: a passenger, or an obstacle that stands", ParamSchema<Idle::Params>());
    r.add<JointPoses, JointPosesParams>("joint_poses", "any robot with a joint_motor: its joints through a list of poses, each held a while", JointPosesParams::schema());
    r.add<Drive, DriveParams>("drive", "any robot with a differential_drive: its wheels at set rim speeds", DriveParams::schema());
    return r;
  }();
  return registry;
}

}  // namespace swarmsim::behaviours
