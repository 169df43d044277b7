#pragma once
// Explicit, self-describing registration: each controller, sensor or
// actuator type registers by name with its parameter schema and a one-line
// description. Names are resolved while a world is built (unknown names are
// errors that list the valid ones); `swarmsim list` prints every registry.
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fields.h"
#include "params.h"
#include "surroundings.h"

namespace swarmsim {

template <class Base, class... Args>
class Registry {
 public:
  struct Type {
    std::string name;
    std::string description;
    std::vector<ParamInfo> params;
    // Sensor and actuator types the robot's model must declare (a
    // controller's T::kDevices), checked when a scenario is prepared.
    std::vector<std::string> devices;
    // The atomic subtasks a controller reports (its T::kSubtasks,
    // ControllerStatus::subtask): the roles a scenario's task graph can
    // name.
    std::vector<std::string> subtasks;
    // Devices: several of this type may be declared on one robot, one per
    // value of this parameter (T::kOnePer, e.g. a camera's mount); empty:
    // at most one per robot.
    std::string one_per;
    // Parameters that do not fit where the robots will work (a
    // controller's static T::misfits(const P&, const Surroundings&)),
    // checked when a scenario is prepared; empty when T has none.
    std::function<std::vector<MisfitParam>(const std::vector<ParamEntry>&, const Surroundings&)>
        misfits;
    // Checks entries without building anything.
    std::function<std::vector<ParamError>(const std::vector<ParamEntry>&)> check;
    // Builds an instance from entries that passed check().
    std::function<std::unique_ptr<Base>(const std::vector<ParamEntry>&, Args...)> create;
    // Gives an instance made by create() new entries that passed check();
    // empty when T cannot change its parameters once built.
    std::function<void(Base&, const std::vector<ParamEntry>&)> reconfigure;
    // Where it comes from: empty for swarmsim's own, else the plugin
    // library's path (set when a plugin's types join a catalogue).
    std::string origin;
    static constexpr auto fields() {
      return std::tuple{field("name", &Type::name), field("description", &Type::description),
          field("params", &Type::params), field("devices", &Type::devices),
          field("subtasks", &Type::subtasks), field("one_per", &Type::one_per),
          field("misfits", &Type::misfits), field("check", &Type::check), field("create", &Type::create),
          field("reconfigure", &Type::reconfigure), field("origin", &Type::origin)};
    }
  };
  static_assert(describesEveryMember<Type>());

  // T must be constructible as T(const P&, Args...); it can be reconfigured
  // during a run when it has reconfigure(const P&), and names the devices
  // it needs in T::kDevices.
  template <class T, class P>
  Registry& add(std::string name, std::string description, ParamSchema<P> schema) {
    auto shared = std::make_shared<const ParamSchema<P>>(std::move(schema));
    std::function<void(Base&, const std::vector<ParamEntry>&)> reconfigure;
    if constexpr (requires(T& t, const P& p) { t.reconfigure(p); })
      reconfigure = [shared](Base& instance, const std::vector<ParamEntry>& entries) {
        P p{};
        shared->apply(entries, p);
        static_cast<T&>(instance).reconfigure(p);
      };
    std::vector<std::string> devices;
    if constexpr (requires { T::kDevices; }) devices.assign(T::kDevices.begin(), T::kDevices.end());
    std::vector<std::string> subtasks;
    if constexpr (requires { T::kSubtasks; }) subtasks.assign(T::kSubtasks.begin(), T::kSubtasks.end());
    std::string one_per;
    if constexpr (requires { T::kOnePer; }) one_per = T::kOnePer;
    std::function<std::vector<MisfitParam>(const std::vector<ParamEntry>&, const Surroundings&)> misfits;
    if constexpr (requires(const P& p, const Surroundings& s) { T::misfits(p, s); })
      misfits = [shared](const std::vector<ParamEntry>& entries, const Surroundings& around) {
        P p{};
        shared->apply(entries, p);
        return T::misfits(p, around);
      };
    types_.push_back(Type{
        std::move(name), std::move(description), shared->info(), std::move(devices),
        std::move(subtasks), std::move(one_per), std::move(misfits),
        [shared](const std::vector<ParamEntry>& entries) {
          P p{};
          return shared->apply(entries, p);
        },
        [shared](const std::vector<ParamEntry>& entries, Args... args) -> std::unique_ptr<Base> {
          P p{};
          shared->apply(entries, p);
          return std::make_unique<T>(p, args...);
        },
        std::move(reconfigure), {}});
    return *this;
  }

  // A type taken from another registry (a plugin's, into a catalogue).
  Registry& insert(Type type) {
    types_.push_back(std::move(type));
    return *this;
  }

  const Type* find(std::string_view name) const {
    for (const auto& t : types_)
      if (t.name == name) return &t;
    return nullptr;
  }
  // In the order they were added; a Type never moves once added.
  const std::deque<Type>& types() const { return types_; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& t : types_) out.push_back(t.name);
    return out;
  }

 private:
  std::deque<Type> types_;
};

class Controller;
struct ControllerContext;
using ControllerRegistry = Registry<Controller, const ControllerContext&>;
class Observer;
struct ObserverContext;
using ObserverRegistry = Registry<Observer, const ObserverContext&>;

}  // namespace swarmsim
