#include "scenario/yaml_reader.h"

#include <algorithm>

namespace swarmsim::scenario {

namespace {

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// An empty value (`key:`) has its mark on the next line; its key's is the
// place the user looks at.
Field valueField(const YAML::Node& key, const YAML::Node& value, const std::string& path) {
  return {value, path, value.IsNull() ? key.Mark() : value.Mark()};
}

std::string kindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    default: return "nothing";
  }
}

int oneBased(int mark) { return mark >= 0 ? mark + 1 : 0; }

}  // namespace

Field Field::operator[](std::string_view key) const {
  if (node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key)
        return valueField(it->first, it->second, childPath(path, std::string(key)));
  return {YAML::Node(YAML::NodeType::Undefined), childPath(path, std::string(key)), mark};
}

std::vector<Field> Field::items() const {
  std::vector<Field> out;
  if (!node.IsSequence()) return out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back({node[i], path + "[" + std::to_string(i) + "]", node[i].Mark()});
  return out;
}

std::vector<std::pair<Field, Field>> Field::entries() const {
  std::vector<std::pair<Field, Field>> out;
  if (!node.IsMap()) return out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    const std::string child = childPath(path, key);
    out.emplace_back(Field{it->first, child, it->first.Mark()},
                     valueField(it->first, it->second, child));
  }
  return out;
}

std::string Range::text() const {
  if (max == kInfinity)
    return (open_min ? "> " : ">= ") + formatNumber(min);
  return (open_min ? "in (" : "in [") + formatNumber(min) + ", " + formatNumber(max) + "]";
}

SourceLocation Reader::where(const Field& f) const {
  return {file_, oneBased(f.mark.line), oneBased(f.mark.column), f.path};
}

void Reader::error(const Field& f, std::string message) {
  report({where(f), std::move(message)});
}

void Reader::report(Diagnostic d) {
  const auto samePlace = [&](const Diagnostic& e) {
    return e.where.file == d.where.file && e.where.line == d.where.line &&
           e.where.column == d.where.column && e.where.key_path == d.where.key_path;
  };
  if (std::none_of(diagnostics_.begin(), diagnostics_.end(), samePlace))
    diagnostics_.push_back(std::move(d));
}

bool Reader::map(const Field& f) {
  if (!f.present()) return false;
  if (!f.node.IsMap()) {
    error(f, "expected a mapping, got " + kindOf(f.node));
    return false;
  }
  std::vector<std::string> seen;
  for (const auto& [key, value] : f.entries()) {
    if (!key.node.IsScalar())
      error(key, "expected a name as key, got " + kindOf(key.node));
    else if (std::find(seen.begin(), seen.end(), key.node.Scalar()) != seen.end())
      error(key, "key '" + key.node.Scalar() + "' is given twice");
    else
      seen.push_back(key.node.Scalar());
  }
  return true;
}

bool Reader::map(const Field& f, const Keys& valid, const Keys& required) {
  if (!map(f)) return false;
  for (const auto& [key, value] : f.entries()) {
    if (key.node.IsScalar() &&
        std::find(valid.begin(), valid.end(), key.node.Scalar()) == valid.end())
      error(key, "unknown key '" + key.node.Scalar() + "'; valid: " +
                     joinNames({valid.begin(), valid.end()}, ", "));
  }
  for (const auto name : required)
    if (!f[name].present()) error(f[name], "missing required key '" + std::string(name) + "'");
  return true;
}

bool Reader::list(const Field& f) {
  if (!f.present()) return false;
  if (f.node.IsSequence()) return true;
  error(f, "expected a list, got " + kindOf(f.node));
  return false;
}

std::optional<std::string_view> Reader::oneOf(const Field& f, const Keys& choices) {
  const std::string names = joinNames({choices.begin(), choices.end()}, ", ");
  std::optional<std::string_view> found;
  for (const auto name : choices) {
    if (!f[name].present()) continue;
    if (found) {
      error(f[name], "give only one of " + names + "; '" + std::string(*found) +
                         "' is given already");
      return std::nullopt;
    }
    found = name;
  }
  if (!found) error(f, "expected one of " + names);
  return found;
}

std::optional<std::string> Reader::scalar(const Field& f, std::string_view expected) {
  if (f.node.IsScalar()) return f.node.Scalar();
  error(f, "expected " + std::string(expected) + ", got " + kindOf(f.node));
  return std::nullopt;
}

bool readName(Reader& r, const Field& f, std::string& out, TakenNames& taken) {
  if (!r.read(f, out)) return false;
  const auto [first, fresh] = taken.emplace(out, f.path);
  if (!fresh) r.error(f, "name '" + out + "' is already used by " + first->second);
  return true;
}

void readParamEntries(Reader& r, const Field& f, std::vector<ParamEntry>& entries,
                      std::vector<SourceLocation>& where) {
  if (!r.map(f)) return;
  for (const auto& [key, value] : f.entries()) {
    const auto text = r.scalar(value, "a number, string or boolean");
    if (!key.node.IsScalar() || !text) continue;
    entries.push_back({key.node.Scalar(), *text});
    where.push_back(r.where(key));
  }
}

}  // namespace swarmsim::scenario
