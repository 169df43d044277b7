// Self-organised aggregation, as cockroaches do it (Jeanson et al. 2005;
// Garnier et al. 2008): a robot walks at random and stops near others with
// a probability that grows with how many it sees; a stopped robot leaves
// with a probability that falls with how many it sees. Clusters grow, and
// large ones hold. An observer counts the clusters.
#include <swarmsim/control/device_types.h>
#include <swarmsim/control/plugin.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

using namespace swarmsim;

// Per-second rates as the probability of an event in one control step.
double chance(double rate, double dt) { return 1 - std::exp(-rate * dt); }

struct AggregationParams {
  double speed = 0.08;        // m/s, walking
  double near = 0.3;          // m, centre to centre: the robots it counts
  double stop_rate = 0.3;     // per second, per robot near, while walking
  double leave_rate = 0.1;    // per second while stopped, divided by (1 + near^2)
  double turn_rate = 0.3;     // per second: random turns while walking
  double avoid_above = 0.3;   // proximity reading that makes it turn away
  static ParamSchema<AggregationParams> schema() {
    using P = AggregationParams;
    return ParamSchema<P>()
        .number("speed", &P::speed, "walking speed (m/s)", 0.01, 0.3)
        .number("near", &P::near, "robots seen within this count (m, centre to centre)", 0.12, 20)
        .number("stop_rate", &P::stop_rate, "stops per second per robot near, while walking", 0, 100)
        .number("leave_rate", &P::leave_rate,
                "departures per second while stopped, divided by 1 + (robots near)^2", 0, 100)
        .number("turn_rate", &P::turn_rate, "random turns per second while walking", 0, 100)
        .number("avoid_above", &P::avoid_above, "proximity reading that makes it turn away", 0.01, 1);
  }
};

class Aggregation : public Controller {
 public:
  static constexpr std::array kDevices{device_types::kProximityRing, device_types::kOmnidirectionalCamera,
                                        device_types::kDifferentialDrive};
  static constexpr std::array<std::string_view, 2> kSubtasks{"walk", "stay"};

  Aggregation(const AggregationParams& p, const ControllerContext& context)
      : p_(p), dt_(context.control_step), random_(*context.random) {}
  void reconfigure(const AggregationParams& p) { p_ = p; }

  void step(const Readings& in, Commands& out) override {
    out.leds = colours::green;  // seen by the others' cameras
    const auto seen = static_cast<double>(std::count_if(in.camera.begin(), in.camera.end(), [&](const CameraBlob& b) {
      return b.colour == colours::green && b.distance < p_.near;
    }));
    if (staying_) {
      if (random_.uniform() < chance(p_.leave_rate / (1 + seen * seen), dt_)) {
        staying_ = false;
        turn_for_ = random_.uniform(0.5, 2.0);  // turn away from the cluster first
      }
    } else if (seen > 0 && random_.uniform() < chance(p_.stop_rate * seen, dt_)) {
      staying_ = true;
    }
    if (staying_) {
      out.left_wheel_speed = out.right_wheel_speed = 0;
      return;
    }
    // Walk: straight on, away from whatever the ring sees, turning now and then.
    double push_left = 0, push_right = 0, nearest = 0;
    for (const ProximityReading& r : in.proximity) {
      if (std::cos(r.angle) < 0) continue;  // behind it
      nearest = std::max(nearest, r.value);
      (std::sin(r.angle) >= 0 ? push_left : push_right) += r.value;
    }
    if (turn_for_ <= 0 && random_.uniform() < chance(p_.turn_rate, dt_)) turn_for_ = random_.uniform(0.2, 1.5);
    if (nearest > p_.avoid_above || turn_for_ > 0) {
      const double away = push_left > push_right ? -1 : 1;  // from the nearer side
      out.left_wheel_speed = -away * p_.speed;
      out.right_wheel_speed = away * p_.speed;
      turn_for_ -= dt_;
      return;
    }
    out.left_wheel_speed = out.right_wheel_speed = p_.speed;
  }

  ControllerStatus status() const override { return {staying_ ? "stay" : "walk"}; }

 private:
  AggregationParams p_;
  double dt_;
  RandomStream& random_;
  bool staying_ = false;
  double turn_for_ = 0;  // s of turning left
};

// Clusters: robots closer than `link` (centre to centre) are in one
// cluster, and so are robots linked through others.
struct ClustersParams {
  double link = 0.3;        // m: two and a half bodies of the foot-bot of the studies
  double stop_share = 0;    // end the run once one cluster holds this share of the robots; 0: never
  static ParamSchema<ClustersParams> schema() {
    using P = ClustersParams;
    return ParamSchema<P>()
        .number("link", &P::link, "robots closer than this are in one cluster (m, centre to centre)", 0.01, 10)
        .number("stop_share", &P::stop_share,
                "end the run once the largest cluster holds this share of the robots; 0: never", 0, 1);
  }
};

class Clusters : public Observer {
 public:
  Clusters(const ClustersParams& p, const ObserverContext&) : p_(p) {}

  std::vector<std::string> columns() const override { return {"count", "largest_share"}; }

  void observe(const RunView& run, std::span<double> row) override {
    std::vector<std::size_t> robots;
    for (std::size_t k = 0; k < run.robots.size(); ++k)
      if (run.robots[k].presence == RobotPresence::working) robots.push_back(k);
    // Union-find over the pairs within `link`.
    std::vector<std::size_t> root(robots.size());
    std::iota(root.begin(), root.end(), 0);
    const auto find = [&](std::size_t k) {
      while (root[k] != k) k = root[k] = root[root[k]];
      return k;
    };
    for (std::size_t a = 0; a < robots.size(); ++a)
      for (std::size_t b = a + 1; b < robots.size(); ++b) {
        const RobotView &ra = run.robots[robots[a]], &rb = run.robots[robots[b]];
        if (std::hypot(ra.x - rb.x, ra.y - rb.y) < p_.link) root[find(a)] = find(b);
      }
    std::vector<std::size_t> size(robots.size(), 0);
    for (std::size_t k = 0; k < robots.size(); ++k) ++size[find(k)];
    count_ = static_cast<double>(std::count_if(size.begin(), size.end(), [](std::size_t s) { return s > 0; }));
    largest_ = robots.empty() ? 0
                              : static_cast<double>(*std::max_element(size.begin(), size.end())) /
                                    static_cast<double>(robots.size());
    if (samples_ == 0) first_largest_ = largest_;
    largest_sum_ += largest_;
    ++samples_;
    if (std::isnan(half_time_) && largest_ >= 0.5) half_time_ = run.time;
    row[0] = count_;
    row[1] = largest_;
  }

  std::optional<std::string> stopReason() const override {
    if (p_.stop_share > 0 && largest_ >= p_.stop_share)
      return "one cluster holds " + std::to_string(std::lround(100 * largest_)) + " % of the robots";
    return std::nullopt;
  }

  std::vector<ObserverMetric> metrics() const override {
    return {{"first_largest_share", first_largest_},
            {"final_count", count_},
            {"final_largest_share", largest_},
            {"mean_largest_share", largest_sum_ / static_cast<double>(samples_)},
            {"half_time", half_time_}};
  }

 private:
  ClustersParams p_;
  double count_ = 0, largest_ = 0, first_largest_ = 0, largest_sum_ = 0;
  double half_time_ = std::nan("");  // s, when one cluster first held half the robots
  long samples_ = 0;
};

}  // namespace

SWARMSIM_PLUGIN(registry) {
  registry.add<Aggregation, AggregationParams>(
      "aggregation", "walks at random; stops near others, the more likely the more it sees, and stays",
      AggregationParams::schema());
  registry.add<Clusters, ClustersParams>("clusters", "clusters of robots closer than `link`: count, largest share",
                                         ClustersParams::schema());
}
