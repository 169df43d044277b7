#include "model/prediction.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "common/json.h"
#include "simulation/allocation.h"

namespace swarmsim::model {

namespace {

// printf into `out`.
template <class... Values>
void append(std::string& out, const char* format, Values... values) {
  char line[512];
  std::snprintf(line, sizeof line, format, values...);
  out += line;
}

std::string onsetText(const behaviours::HarvesterStorerParams& p) {
  std::string text;
  if (p.onset == "fixed")
    append(text, "fixed onset %g steps", p.onset_steps);
  else if (p.onset == "ratio")
    append(text, "ratio onset, k = %g, window %g waits", p.ratio_exponent, p.window);
  else
    append(text, "own-average onset, window %g waits", p.window);
  return text;
}

}  // namespace

Result<ModelPrediction> predict(const scenario::ScenarioDefinition& s) {
  const auto flow = predictFlow(s);
  if (!flow) return flow.errors();
  ModelPrediction p{harvesterStorerParams(s).value(), *flow, std::nullopt, {}};
  auto dynamics = predictAllocation(s, *flow);
  if (dynamics)
    p.dynamics = std::move(*dynamics);
  else
    p.dynamics_missing = dynamics.errors().front().message;
  return p;
}

std::string describe(const ModelPrediction& prediction, const scenario::ScenarioDefinition& s) {
  const FlowPrediction& f = prediction.flow;
  const double length = static_cast<double>(s.control_steps) * s.world.physics.control_step;
  const double share = f.robots > 0 ? f.storers / static_cast<double>(f.robots) : 0.0;
  std::string out;
  append(out, "%s: %ld harvester_storer robots at %g m/s (offering %g m/s, seeking %g m/s)\n",
         s.name.c_str(), f.robots, f.speed, f.offer_speed, f.seek_speed);
  out += "flow balance (no interference, no waiting, no switching):\n";
  append(out, "  x: source edge %.3f m, exchange zone %.3f-%.3f m, nest edge %.3f m\n",
         f.source_edge, f.exchange_near, f.exchange_far, f.nest_edge);
  append(out,
         "  meeting point x_m = %.3f m: %.1f s into the zone for harvesters, %.1f s for storers\n",
         f.meeting_point, f.offer_time, f.seek_time);
  append(out,
         "  harvesters: T_h = %.1f s (%.3f m to the source, %.3f m to the zone, %.1f s in it)\n",
         f.harvest_cycle, f.harvest_leg, f.exchange_near - f.source_edge, f.offer_time);
  append(out,
         "  storers: T_s = %.1f s (%.3f m to the nest, %.3f m back to the zone, %.1f s in it)\n",
         f.store_cycle, f.store_leg, f.nest_edge - f.exchange_far, f.seek_time);
  append(out, "  r_t = T_s / T_h = %.3f: %.2f storers, %.2f harvesters (storer share %.3f)\n",
         f.ratio, f.storers, f.harvesters, share);
  append(out, "  rate N / (T_h + T_s) = %.4f prey/s: %.0f prey in %.0f s\n", f.delivery_rate,
         f.prey_per_run, length);
  if (!prediction.dynamics) {
    out += "allocation dynamics not modelled: " + prediction.dynamics_missing + "\n";
    if (!s.events.empty()) append(out, "  nor the scenario's %zu event(s)\n", s.events.size());
    return out;
  }
  const AllocationDynamics& d = *prediction.dynamics;
  const auto& c = prediction.controller;
  append(out, "allocation dynamics (mean field, all start as harvesters; a = %g, c = %g, %s):\n",
         c.a, c.c, onsetText(c).c_str());
  append(out, "  settled (second half): r = %.3f, storer share %.3f, |r - r_t| = %.3f\n",
         d.settled_ratio, d.settled_share, std::abs(d.settled_ratio - f.ratio));
  append(out, "  P = %.0f prey (%.0f %% of the balance)\n", d.prey, 100 * d.prey / f.prey_per_run);
  const scenario::ConvergenceRule& rule = d.convergence_rule;
  for (const auto& segment : d.segments) {
    out += segment.from > 0 ? "  after the population change at " + std::to_string(static_cast<long>(segment.from)) + " s," : "";
    if (segment.convergence_time)
      append(out, "  converged after %.0f s", *segment.convergence_time);
    else
      out += "  not converged within the segment";
    append(out, " (storer share within %g of its settled value, %g s averages)\n",
           rule.tolerance, rule.window);
  }
  if (d.events_ignored > 0)
    append(out, "  %ld event(s) not modelled (parameter changes, pushes, faults): the rule and the swarm go on as before\n",
           d.events_ignored);
  return out;
}

std::string dynamicsCsv(const ModelPrediction& prediction) {
  std::string out = "step,time,harvest,store,delivered,ratio,storer_share\n";
  if (!prediction.dynamics) return out;
  for (const auto& r : prediction.dynamics->samples) {
    append(out, "%ld,%.10g,%.10g,%.10g,%.10g,", r.step, r.time, r.harvesters, r.storers,
           r.delivered);
    if (const auto ratio = simulation::storerHarvesterRatio(r.storers, r.harvesters))
      append(out, "%.10g", *ratio);
    append(out, ",%.10g\n", simulation::storerShare(r.storers, r.harvesters).value());
  }
  return out;
}

std::string predictionJson(const ModelPrediction& prediction,
                           const scenario::ScenarioDefinition& scenario) {
  const auto number = jsonNumber;
  const FlowPrediction& flow = prediction.flow;
  std::ostringstream out;
  out << "{\n  \"scenario\": " << jsonQuoted(scenario.name) << ",\n";
  out << "  \"tier\": \"model\",\n";
  out << "  \"robots\": " << flow.robots << ",\n";
  out << "  \"optimal_ratio\": " << number(flow.ratio) << ",\n";
  out << "  \"prey_bound\": " << number(flow.prey_per_run);
  if (const auto& d = prediction.dynamics) {
    const auto orNull = [&](const std::optional<double>& v) { return v ? number(*v) : "null"; };
    out << ",\n  \"ratio\": " << number(d->settled_ratio) << ",\n";
    out << "  \"storer_share\": " << number(d->settled_share) << ",\n";
    out << "  \"prey_delivered\": " << number(d->prey) << ",\n";
    out << "  \"convergence_time\": " << orNull(d->convergence_time) << ",\n";
    out << "  \"convergence\": [";
    for (std::size_t k = 0; k < d->segments.size(); ++k)
      out << (k ? ", " : "") << "{\"from\": " << number(d->segments[k].from)
          << ", \"time\": " << orNull(d->segments[k].convergence_time) << "}";
    out << "],\n";
    // Parameter changes, pushes and faults are not modelled.
    out << "  \"events_ignored\": " << d->events_ignored;
  }
  out << "\n}\n";
  return out.str();
}

}  // namespace swarmsim::model
