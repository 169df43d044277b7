#include "scenario/parameters.h"

#include <algorithm>
#include <cctype>

namespace swarmsim::scenario {

namespace {

constexpr std::string_view kOpen = "${";

bool isName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_';
  });
}

std::string declared(const ParameterValues& values) {
  std::vector<std::string> names;
  for (const auto& [name, value] : values) names.push_back(name);
  return names.empty() ? "(none)" : joinNames(names, ", ");
}

// A value holding ${ would be substituted again when resolved_yaml is
// loaded, so it could not reproduce the run.
const std::string kNoNesting = "a parameter value cannot contain '${'";

void substituteScalar(Reader& r, const Field& f, const ParameterValues& values) {
  const std::string& text = f.node.Scalar();
  std::string out;
  std::size_t done = 0;
  for (auto open = text.find(kOpen); open != std::string::npos; open = text.find(kOpen, done)) {
    const auto close = text.find('}', open);
    if (close == std::string::npos) return r.error(f, "'${' without a closing '}'");
    const std::string name = text.substr(open + kOpen.size(), close - open - kOpen.size());
    const auto value = values.find(name);
    if (value == values.end())
      return r.error(f, "undefined parameter '" + name + "'; declared: " + declared(values));
    out += text.substr(done, open - done) + value->second;
    done = close + 1;
  }
  if (done == 0) return;
  YAML::Node node = f.node;
  node = out + text.substr(done);
}

void substitute(Reader& r, const Field& f, const ParameterValues& values) {
  if (f.node.IsScalar()) return substituteScalar(r, f, values);
  for (const auto& item : f.items()) substitute(r, item, values);
  for (const auto& [key, value] : f.entries()) substitute(r, value, values);
}

}  // namespace

ParameterValues readParameters(Reader& r, const Field& block, const ParameterValues& overrides) {
  ParameterValues values;
  if (r.map(block))
    for (const auto& [key, value] : block.entries()) {
      if (!key.node.IsScalar()) continue;
      const std::string name = key.node.Scalar();
      if (!isName(name)) r.error(key, "a parameter name has only letters, digits and '_'");
      const auto text = r.scalar(value, "a number, string or boolean");
      if (text && text->find(kOpen) != std::string::npos) r.error(value, kNoNesting);
      values.emplace(name, text.value_or(""));
    }
  for (const auto& [name, text] : overrides) {
    const SourceLocation command_line{"command line", 0, 0, "--param " + name};
    if (!values.contains(name))
      r.report({command_line, "unknown parameter '" + name + "'; declared: " + declared(values)});
    else if (text.find(kOpen) != std::string::npos)
      r.report({command_line, kNoNesting});
    else
      values[name] = text;
  }
  return values;
}

void substituteParameters(Reader& r, const Field& document, const ParameterValues& values) {
  for (const auto& [key, value] : document.entries())
    if (key.node.Scalar() != "parameters") substitute(r, value, values);
}

}  // namespace swarmsim::scenario
