// The ring other robots' grippers latch on to, with the contact sensing that
// tells how many grippers hold it. Its parameters are the body's
// GrippableRing (the model loader reads them through grippableRing()).
#include "robots/device.h"

namespace swarmsim::robots {

namespace {

ParamSchema<world::GrippableRing> ringSchema() {
  using P = world::GrippableRing;
  return ParamSchema<P>()
      .number("radius", &P::radius, "of the ring's outer surface (m)", 0.001, 2)
      .number("height", &P::height, "of the ring's centre above the floor (m)", 0, 2)
      .number("thickness", &P::thickness, "top to bottom (m)", 0.001, 1);
}

class GrippableRingSensor : public Sensor {
 public:
  explicit GrippableRingSensor(const world::GrippableRing&) {}
  void read(const SensingContext& context, ReadingBuffers& out) const override {
    out.gripped_by = context.world.grippedBy(context.body);
  }
  double bodyReach() const override { return 0; }
};

}  // namespace

world::GrippableRing grippableRing(const std::vector<ParamEntry>& params) {
  world::GrippableRing ring;
  ringSchema().apply(params, ring);
  ring.present = true;
  return ring;
}

void registerGrippableRing(SensorRegistry& registry) {
  registry.add<GrippableRingSensor, world::GrippableRing>(
      std::string(device_types::kGrippableRing),
      "the ring others' grippers hold; reads how many grippers hold it",
      ringSchema());
}

}  // namespace swarmsim::robots
