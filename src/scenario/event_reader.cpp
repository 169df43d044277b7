#include "scenario/event_reader.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "scenario/regions.h"

namespace swarmsim::scenario {

namespace {

// The robots of each group as events change them, in firing order, so that
// an event that asks for more robots than there are is refused here.
struct Roster {
  std::vector<long> working;     // per group: present, not disabled
  std::vector<std::size_t> owner;  // per robot id so far: its group
  std::set<long> named;          // ids already removed or disabled by name
  // Per group: whether an earlier event drew its robots at random. Robots
  // named after that might have been drawn already.
  std::vector<bool> drawn;
  std::vector<std::vector<ParamEntry>> params;  // per group, as set events leave them
};

// What an action's reader reads from and updates.
struct EventReading {
  Reader& r;
  const Field& item;       // the event
  const Field& value;      // its action's key, e.g. `remove: 3`
  std::string_view name;   // that key
  const EventDefinition& event;  // its time, group and place
  const ScenarioDefinition& s;
  const ControllerRegistry& controllers;
  Roster& roster;
};

// An event action: the key that names it, the further keys only it takes,
// and its reader, which returns nullopt when the event does nothing.
struct ActionType {
  std::string_view name;
  Keys keys;
  std::size_t index;  // of its type in EventAction
  bool needs_bodies;
  std::optional<EventAction> (*read)(EventReading&);
};

// The table entry of action type A, whose reader fills an A and says
// whether it does anything.
template <class A, bool (*read)(EventReading&, A&)>
ActionType action(std::string_view name, Keys keys = {}) {
  return {name, std::move(keys), EventAction(std::in_place_type<A>).index(), BodyAction<A>,
          [](EventReading& e) -> std::optional<EventAction> {
            A action;
            if (!read(e, action)) return std::nullopt;
            return action;
          }};
}

// remove: 3 (a seeded draw among the group's working robots) or remove: [0, 4]
// (ids). Robots that `stop` (removed, disabled) no longer work. True when
// any robot is struck.
bool readStruckRobots(EventReading& e, bool stops, StruckRobots& struck) {
  Reader& r = e.r;
  const Field& f = e.value;
  const EventDefinition& event = e.event;
  const ScenarioDefinition& s = e.s;
  Roster& roster = e.roster;
  const auto mixed = [&](std::size_t group) {
    return "robots of group '" + s.groups[group].name +
           "' were drawn at random by an earlier event, which may have taken this one; name "
           "robots by id before drawing any";
  };
  if (f.node.IsSequence()) {
    for (const auto& id_item : f.items()) {
      long id = 0;
      if (!r.read(id_item, id, Range::atLeast(0))) continue;
      if (id >= static_cast<long>(roster.owner.size())) {
        r.error(id_item, "no robot " + std::to_string(id) + " at " + formatNumber(event.at) + " s" +
                             (roster.owner.empty() ? " (there are none)"
                                                   : " (ids 0 to " +
                                                         std::to_string(roster.owner.size() - 1) + ")"));
      } else if (const auto group = roster.owner[static_cast<std::size_t>(id)];
                 roster.drawn[group]) {
        r.error(id_item, mixed(group));
      } else if (stops ? !roster.named.insert(id).second : roster.named.contains(id)) {
        r.error(id_item, "robot " + std::to_string(id) + " is already removed or disabled by then");
      } else {
        struck.robots.push_back(id);
        if (stops) --roster.working[roster.owner[static_cast<std::size_t>(id)]];
      }
    }
    return !struck.robots.empty();
  }
  if (!r.read(f, struck.count, Range::atLeast(0))) return false;
  if (struck.count == 0) return false;
  if (stops) roster.drawn[event.group] = true;
  long& working = roster.working[event.group];
  if (struck.count > working)
    r.error(f, "cannot " + std::string(e.name) + " " + std::to_string(struck.count) + " robots: group '" +
                   s.groups[event.group].name + "' has " + std::to_string(working) + " working at " +
                   formatNumber(event.at) + " s");
  else if (stops)
    working -= struck.count;
  return true;
}

bool readRemove(EventReading& e, RemoveAction& remove) { return readStruckRobots(e, true, remove); }

bool readDisable(EventReading& e, DisableAction& disable) { return readStruckRobots(e, true, disable); }

bool readAdd(EventReading& e, AddAction& add) {
  if (!e.r.read(e.value, add.count, {0, 100000})) return false;
  add.placement = e.s.groups[e.event.group].placement;
  if (e.item["placement"].present() && e.r.map(e.item["placement"], regionKeys(), {}))
    if (auto placement = readRegion(e.r, e.item["placement"], e.s.world.arena.outline))
      add.placement = *placement;
  e.roster.working[e.event.group] += add.count;
  e.roster.owner.insert(e.roster.owner.end(), static_cast<std::size_t>(add.count), e.event.group);
  return add.count > 0;
}

// The group's parameters with the event's written over them; returns where
// each of them was written.
std::vector<SourceLocation> readParameterChange(EventReading& e, std::vector<ParamEntry>& current,
                                                SetAction& set) {
  std::vector<ParamEntry> change;
  std::vector<SourceLocation> change_where;
  readParamEntries(e.r, e.value, change, change_where);
  set.params = current;
  std::vector<SourceLocation> where(current.size(), e.event.where);
  for (std::size_t i = 0; i < change.size(); ++i) {
    const auto same = std::find_if(set.params.begin(), set.params.end(),
                                   [&](const ParamEntry& p) { return p.key == change[i].key; });
    if (same != set.params.end()) {
      same->text = change[i].text;
      where[static_cast<std::size_t>(same - set.params.begin())] = change_where[i];
    } else {
      set.params.push_back(change[i]);
      where.push_back(change_where[i]);
    }
  }
  current = set.params;
  return where;
}

// A parameter change is an event even when it changes nothing.
bool readSet(EventReading& e, SetAction& set) {
  const auto& controller = e.s.groups[e.event.group].controller;
  const auto* type = e.controllers.find(controller.name);
  if (!type) return true;  // reported with the group
  if (!type->reconfigure) {
    e.r.error(e.value, "controller '" + controller.name + "' cannot change its parameters during a run");
    return true;
  }
  const auto where = readParameterChange(e, e.roster.params[e.event.group], set);
  for (const auto& error : type->check(set.params)) e.r.report({where[error.entry], error.message});
  return true;
}

bool readPush(EventReading& e, PushAction& push) {
  if (!e.item["impulse"].present()) e.r.error(e.item, "a 'push' event needs an 'impulse' [x, y, z] in N s");
  e.r.read(e.item["impulse"], push.impulse, {-1e6, 1e6});
  return readStruckRobots(e, false, push);
}

// What a fault event breaks: exactly one of sensor (with its mode), wheels,
// gripper or battery.
void readBrokenPart(Reader& r, const Field& item, FaultDefinition& fault) {
  using Kind = FaultDefinition::Kind;
  using Mode = FaultDefinition::Mode;
  const auto part = r.oneOf(item, {"sensor", "wheels", "gripper", "battery"});
  if (!part) return;
  if (*part == "sensor") {
    fault.kind = Kind::sensor;
    r.read(item["sensor"], fault.sensor);
    if (!item["mode"].present()) r.error(item, "a sensor fault needs a 'mode': stuck, noisy or silent");
    r.choice(item["mode"], fault.mode,
             {{"stuck", Mode::stuck}, {"noisy", Mode::noisy}, {"silent", Mode::silent}});
    if (item["noise"].present() && fault.mode != Mode::noisy)
      r.error(item["noise"], "only a noisy sensor has a 'noise'");
    r.read(item["noise"], fault.noise, {0, 10});
    return;
  }
  for (const char* key : {"mode", "noise"})
    if (item[key].present()) r.error(item[key], std::string("only a sensor fault has a '") + key + "'");
  bool value = true;  // the one value gripper and battery take
  if (*part == "wheels") {
    fault.kind = Kind::wheels;
    r.read(item["wheels"], fault.strength, {0, 1});
  } else if (*part == "gripper") {
    fault.kind = Kind::gripper;
    r.choice(item["gripper"], value, {{"jammed", true}});
  } else {
    fault.kind = Kind::battery;
    r.choice(item["battery"], value, {{"empty", true}});
  }
}

bool readFault(EventReading& e, FaultAction& fault) {
  readBrokenPart(e.r, e.item, fault.fault);
  return readStruckRobots(e, false, fault);
}

// In the order `expected one of` lists them.
const std::vector<ActionType>& actionTypes() {
  static const std::vector<ActionType> types{
      action<RemoveAction, readRemove>("remove"),
      action<DisableAction, readDisable>("disable"),
      action<AddAction, readAdd>("add", {"placement"}),
      action<SetAction, readSet>("set"),
      action<PushAction, readPush>("push", {"impulse"}),
      action<FaultAction, readFault>("fault", {"sensor", "mode", "noise", "wheels", "gripper", "battery"}),
  };
  return types;
}

const ActionType& typeOf(const EventAction& action) {
  const auto& types = actionTypes();
  return *std::find_if(types.begin(), types.end(),
                       [&](const ActionType& t) { return t.index == action.index(); });
}

std::string article(std::string_view word) {
  return std::string(word.find_first_of("aeiou") == 0 ? "an '" : "a '") + std::string(word) + "'";
}

}  // namespace

void readEvents(Reader& r, const Field& f, const ControllerRegistry& controllers, ScenarioDefinition& s) {
  if (!f.present() || !r.list(f)) return;
  const auto& types = actionTypes();
  Keys keys{"at"}, names;
  for (const auto& type : types) names.push_back(type.name);
  keys.insert(keys.end(), names.begin(), names.end());
  keys.push_back("group");
  for (const auto& type : types) keys.insert(keys.end(), type.keys.begin(), type.keys.end());
  const double control_step = s.world.physics.control_step;
  const double length = static_cast<double>(s.control_steps) * control_step;
  struct Written {
    EventDefinition event;
    Field item;
    const ActionType* type;
  };
  std::vector<Written> read;
  for (const auto& item : f.items()) {
    if (!r.map(item, keys, {"at"})) continue;
    EventDefinition event;
    event.where = r.where(item);
    r.read(item["at"], event.at, Range::atLeast(0));
    // Clamped: a time far past any run must not wrap round to step 0.
    event.step = std::lround(std::min(event.at / control_step, 1e15));
    const auto name = r.oneOf(item, names);
    if (!name) continue;
    const auto& type = *std::find_if(types.begin(), types.end(), [&](const auto& t) { return t.name == *name; });
    for (const auto& other : types)
      for (const auto key : other.keys)
        if (&other != &type && item[key].present())
          r.error(item[key], "only " + article(other.name) + " event has " + article(key));
    read.push_back({std::move(event), item, &type});
  }
  // Events fire in time order; events at the same time, in file order. The
  // order is sorted, not the items: assigning a Field rebinds its YAML node
  // inside the document.
  std::vector<std::size_t> order(read.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return read[a].event.step < read[b].event.step; });
  Roster roster;
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    roster.working.push_back(s.groups[g].count);
    roster.drawn.push_back(false);
    roster.owner.insert(roster.owner.end(), static_cast<std::size_t>(s.groups[g].count), g);
    roster.params.push_back(s.groups[g].controller.params);
  }
  for (const std::size_t k : order) {
    auto& [event, item, type] = read[k];
    const Field value = item[type->name];
    const bool by_id = value.node.IsSequence();
    if (item["group"].present()) {
      std::string name;
      if (!r.read(item["group"], name)) continue;
      const auto found = std::find_if(s.groups.begin(), s.groups.end(),
                                      [&](const auto& g) { return g.name == name; });
      if (found == s.groups.end()) {
        r.error(item["group"], "no robot group '" + name + "'");
        continue;
      }
      event.group = static_cast<std::size_t>(found - s.groups.begin());
      if (by_id) r.error(item["group"], "robots named by id need no group");
    } else if (s.groups.size() != 1 && !by_id) {
      r.error(item, "say which 'group' (the scenario has several)");
      continue;
    }
    if (s.groups.empty()) continue;
    EventReading reading{r, item, value, type->name, event, s, controllers, roster};
    auto action = type->read(reading);
    // Zero robots (a parameter's default) is no event at all.
    if (!action) continue;
    event.action = std::move(*action);
    // An event fires before a control step; the run's last is at length - step.
    if (event.step >= s.control_steps)
      r.error(item["at"], "must come before the run ends at " + formatNumber(length) +
                              " s (the last control step starts at " +
                              formatNumber(length - control_step) + " s)");
    s.events.push_back(std::move(event));
  }
}

void checkEventsForTier(Reader& r, const ScenarioDefinition& s) {
  if (s.tier != Tier::abstract) return;
  for (const auto& event : s.events)
    if (const auto& type = typeOf(event.action); type.needs_bodies)
      r.report({event.where, "a '" + std::string(type.name) +
                                 "' event needs tier: physics (the abstract tier has no bodies)"});
}

}  // namespace swarmsim::scenario
