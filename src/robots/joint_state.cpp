// Encoders and force sensors on any joints of an articulated body: each
// named joint's position, velocity and effort (Readings::joints, in the
// order the declaration names them).
#include "robots/articulated_derivation.h"
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

struct JointStateParams {
  std::string joints;
};

class JointStateSensor : public Sensor {
 public:
  explicit JointStateSensor(const JointStateParams& p) : joints_(jointNames(p.joints)) {}

  void read(const SensingContext& context, ReadingBuffers& out) const override {
    const auto* control = context.world.part<world::JointControl>(context.body);
    out.joints.clear();
    if (!control) return;
    for (const std::string& name : joints_) {
      const std::size_t joint = control->joint(name);
      if (joint == control->jointCount()) continue;
      const world::JointState s = control->state(joint);
      out.joints.push_back({withNoise(s.position, context), withNoise(s.velocity, context),
                            withNoise(s.effort, context)});
    }
  }

  double bodyReach() const override { return 0; }

 private:
  std::vector<std::string> joints_;
};

}  // namespace

void registerJointState(SensorRegistry& registry) {
  registry.add<JointStateSensor, JointStateParams>(
      std::string(device_types::kJointState),
      "encoders and force sensors on named joints: position (rad or m), velocity and effort (N m or N)",
      ParamSchema<JointStateParams>().text("joints", &JointStateParams::joints,
                                           "the URDF joints it reads, space-separated"));
}

}  // namespace swarmsim::robots
