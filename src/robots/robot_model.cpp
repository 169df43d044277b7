#include "robots/robot_model.h"

#include <algorithm>

namespace swarmsim::robots {

namespace {
template <class T>
const T* findByName(const std::vector<T>& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const Link* RobotModel::link(std::string_view name) const { return findByName(links, name); }
const Joint* RobotModel::joint(std::string_view name) const { return findByName(joints, name); }

}  // namespace swarmsim::robots
