#pragma once
// The archives that visit a record's description (recording_layout.h): the
// writer, the reader, the checker, and the smallest encoding that bounds a
// table's length; and how each type of value is stored (Codec<T>).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "recording/recording_codec.h"
#include "recording/recording_layout.h"

namespace swarmsim::recording::codec {

// ---- Values -----------------------------------------------------------------

// How a value of type T is stored: write, read, its smallest encoding
// (bytes), and the numbers in it, which must be finite.
template <class T>
struct Codec;

// A value that holds no number.
struct NoNumbers {
  static constexpr int kNumbers = 0;
  template <class T>
  static bool finite(const T&) {
    return true;
  }
};

template <>
struct Codec<bool> : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, bool v) { w.u8(v); }
  static void read(ByteReader& r, bool& v) { v = r.boolean(); }
};

template <class E>
  requires std::is_enum_v<E>
struct Codec<E> : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, E v) { w.u8(static_cast<std::uint8_t>(v)); }
  static void read(ByteReader& r, E& v) { v = static_cast<E>(r.u8()); }
};

template <class F>
  requires std::is_floating_point_v<F>
struct Codec<F> {
  static constexpr std::size_t kSmallest = sizeof(F);
  static constexpr int kNumbers = 1;
  static void write(ByteWriter& w, F v) {
    if constexpr (sizeof(F) == 4)
      w.f32(v);
    else
      w.f64(v);
  }
  static void read(ByteReader& r, F& v) {
    if constexpr (sizeof(F) == 4)
      v = r.f32();
    else
      v = r.f64();
  }
  static bool finite(F v) { return std::isfinite(v); }
};

// Hashes and seeds: all 64 bits, fixed.
template <>
struct Codec<std::uint64_t> : NoNumbers {
  static constexpr std::size_t kSmallest = 8;
  static void write(ByteWriter& w, std::uint64_t v) { w.u64(v); }
  static void read(ByteReader& r, std::uint64_t& v) { v = r.u64(); }
};

// Indices: a varint.
template <>
struct Codec<std::uint32_t> : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, std::uint32_t v) { w.varint(v); }
  static void read(ByteReader& r, std::uint32_t& v) { v = r.varint32(); }
};

template <class T>
  requires(std::is_integral_v<T> && std::is_signed_v<T>)
struct Codec<T> : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, T v) { w.signedVarint(v); }
  static void read(ByteReader& r, T& v) {
    const std::int64_t value = r.signedVarint();
    if (value != static_cast<T>(value))
      r.fail("a number overflows " + std::to_string(8 * sizeof(T)) + " bits");
    v = static_cast<T>(value);
  }
};

// An int kept as the varint of its 32 bits (StoredUnsigned): counts beyond
// int read back as negative, which the checker refuses.
struct UnsignedBits : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, int v) { w.varint(static_cast<std::uint32_t>(v)); }
  static void read(ByteReader& r, int& v) { v = static_cast<int>(r.varint32()); }
};

template <>
struct Codec<std::string> : NoNumbers {
  static constexpr std::size_t kSmallest = 1;
  static void write(ByteWriter& w, const std::string& v) { w.string(v); }
  static void read(ByteReader& r, std::string& v) { v = r.string(); }
};

// Vectors and colours: their components in order.
template <class S, int N, int Options, int MaxRows, int MaxColumns>
struct Codec<Eigen::Matrix<S, N, 1, Options, MaxRows, MaxColumns>> {
  using Value = Eigen::Matrix<S, N, 1, Options, MaxRows, MaxColumns>;
  static constexpr std::size_t kSmallest = N * Codec<S>::kSmallest;
  static constexpr int kNumbers = N;
  static void write(ByteWriter& w, const Value& v) {
    for (int i = 0; i < N; ++i) Codec<S>::write(w, v[i]);
  }
  static void read(ByteReader& r, Value& v) {
    for (int i = 0; i < N; ++i) Codec<S>::read(r, v[i]);
  }
  static bool finite(const Value& v) { return v.allFinite(); }
};

template <class S, std::size_t N>
struct Codec<std::array<S, N>> {
  static constexpr std::size_t kSmallest = N * Codec<S>::kSmallest;
  static constexpr int kNumbers = N;
  static void write(ByteWriter& w, const std::array<S, N>& v) {
    for (const S& s : v) Codec<S>::write(w, s);
  }
  static void read(ByteReader& r, std::array<S, N>& v) {
    for (S& s : v) Codec<S>::read(r, s);
  }
  static bool finite(const std::array<S, N>& v) {
    return std::all_of(v.begin(), v.end(), [](S s) { return Codec<S>::finite(s); });
  }
};

// w, x, y, z.
template <>
struct Codec<Eigen::Quaternionf> {
  static constexpr std::size_t kSmallest = 16;
  static constexpr int kNumbers = 4;
  static void write(ByteWriter& w, const Eigen::Quaternionf& q) {
    for (const float f : {q.w(), q.x(), q.y(), q.z()}) w.f32(f);
  }
  static void read(ByteReader& r, Eigen::Quaternionf& q) {
    const float w = r.f32(), x = r.f32(), y = r.f32(), z = r.f32();
    q = Eigen::Quaternionf(w, x, y, z);
  }
  static bool finite(const Eigen::Quaternionf& q) { return q.coeffs().allFinite(); }
};

// min x, min y, max x, max y.
template <>
struct Codec<world::Box2> {
  using Corner = Codec<world::Vec2>;
  static constexpr std::size_t kSmallest = 2 * Corner::kSmallest;
  static constexpr int kNumbers = 4;
  static void write(ByteWriter& w, const world::Box2& b) {
    Corner::write(w, b.min);
    Corner::write(w, b.max);
  }
  static void read(ByteReader& r, world::Box2& b) {
    Corner::read(r, b.min);
    Corner::read(r, b.max);
  }
  static bool finite(const world::Box2& b) { return b.min.allFinite() && b.max.allFinite(); }
};

// list<T>, a value as a whole: points, names.
template <class T>
struct Codec<std::vector<T>> {
  static constexpr std::size_t kSmallest = 1;
  static constexpr int kNumbers = Codec<T>::kNumbers > 0 ? 2 : 0;
  static void write(ByteWriter& w, const std::vector<T>& v) {
    w.varint(v.size());
    for (const T& t : v) Codec<T>::write(w, t);
  }
  static void read(ByteReader& r, std::vector<T>& v) {
    v.resize(r.count("entries", Codec<T>::kSmallest));
    for (T& t : v) Codec<T>::read(r, t);
  }
  static bool finite(const std::vector<T>& v) {
    return std::all_of(v.begin(), v.end(), [](const T& t) { return Codec<T>::finite(t); });
  }
};

template <class Wanted, class... Rules>
inline constexpr bool kHas = (std::is_same_v<Wanted, Rules> || ...);

template <class T, class... Rules>
using CodecOf =
    std::conditional_t<kHas<StoredUnsigned, Rules...>, UnsignedBits, Codec<std::remove_const_t<T>>>;

// A list's trailing arguments: the description of its entries, or the rules
// its values keep.
template <class... Rest>
struct Described : std::false_type {};
template <class First, class... Rest>
struct Described<First, Rest...> : std::bool_constant<!std::is_base_of_v<Rule, First>> {};
template <class... Rest>
inline constexpr bool kDescribed = Described<Rest...>::value;

template <class First, class... Rest>
const First& first(const First& f, const Rest&...) {
  return f;
}

template <class... Rest>
std::size_t limit(const Rest&... rest) {
  std::size_t entries = kMaxTable;
  (
      [&](const auto& r) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(r)>, AtMost>) entries = r.entries;
      }(rest),
      ...);
  return entries;
}

// ---- Archives ---------------------------------------------------------------

// Where an archive is in the scene, for errors: "body kind 2 (handbot) part
// 3". Built only when an error needs it.
class Location {
 public:
  void enter(const char* noun, std::size_t index) { path_.push_back({noun, index, true, nullptr}); }
  void enterThe(const char* noun) { path_.push_back({noun, 0, false, nullptr}); }
  void leave() { path_.pop_back(); }
  void label(const std::string& name) {
    if (!path_.empty()) path_.back().label = &name;
  }

  std::string where() const {
    std::string at;
    for (const Step& step : path_) {
      if (!at.empty()) at += ' ';
      at += step.indexed ? std::string(step.noun) + " " + std::to_string(step.index)
                         : std::string("the ") + step.noun;
      if (step.label && shows(*step.label)) at += " (" + *step.label + ")";
    }
    return at;
  }
  // "the control step", "zone 1 (nest)'s colour".
  std::string of(const char* field) const {
    const std::string at = where();
    return at.empty() ? std::string("the ") + field : at + "'s " + field;
  }

 private:
  // A name read from a damaged file may be long or binary: it is left out.
  static bool shows(const std::string& name) {
    return !name.empty() && name.size() <= 40 &&
           std::none_of(name.begin(), name.end(),
                        [](unsigned char c) { return c < ' ' || c == 0x7f; });
  }

  struct Step {
    const char* noun;
    std::size_t index;
    bool indexed;
    const std::string* label;
  };
  std::vector<Step> path_;
};

class Writer {
 public:
  explicit Writer(ByteWriter& w) : w_(w) {}

  template <class T, class... Rules>
  void field(const char*, const T& v, const Rules&...) {
    CodecOf<T, Rules...>::write(w_, v);
  }
  template <class T, class... Rest>
  void list(const char*, const char*, const std::vector<T>& v, const Rest&... rest) {
    w_.varint(v.size());
    for (const T& entry : v) {
      if constexpr (kDescribed<Rest...>)
        first(rest...)(*this, entry);
      else
        Codec<T>::write(w_, entry);
    }
  }
  template <class T, class Describe>
  void optional(const char*, const std::optional<T>& v, const Describe& describe) {
    w_.u8(v.has_value());
    if (v) describe(*this, *v);
  }
  template <class Problem>
  void check(const Problem&) {}

 private:
  ByteWriter& w_;
};

// The bytes a record takes at the least, to bound a table's length.
class Smallest {
 public:
  std::size_t bytes() const { return bytes_; }
  template <class T, class... Rules>
  void field(const char*, const T&, const Rules&...) {
    bytes_ += CodecOf<T, Rules...>::kSmallest;
  }
  template <class T, class... Rest>
  void list(const char*, const char*, const std::vector<T>&, const Rest&...) {
    bytes_ += 1;
  }
  template <class T, class Describe>
  void optional(const char*, const std::optional<T>&, const Describe&) {
    bytes_ += 1;
  }
  template <class Problem>
  void check(const Problem&) {}

 private:
  std::size_t bytes_ = 0;
};

class Reader {
 public:
  explicit Reader(ByteReader& r) : r_(r) {}

  template <class T, class... Rules>
  void field(const char* name, T& v, const Rules&...) {
    field_ = name;
    CodecOf<T, Rules...>::read(r_, v);
    if constexpr (kHas<Labels, Rules...>) at_.label(v);
  }
  template <class T, class... Rest>
  void list(const char* name, const char* noun, std::vector<T>& v, const Rest&... rest) {
    field_ = nullptr;
    v.resize(r_.count(name, smallest<T>(rest...), limit(rest...)));
    for (std::size_t i = 0; i < v.size(); ++i) {
      at_.enter(noun, i);
      if constexpr (kDescribed<Rest...>) {
        first(rest...)(*this, v[i]);
      } else {
        Codec<T>::read(r_, v[i]);
      }
      at_.leave();
    }
  }
  template <class T, class Describe>
  void optional(const char* name, std::optional<T>& v, const Describe& describe) {
    field_ = name;
    if (!r_.boolean()) return;
    at_.enterThe(name);
    describe(*this, v.emplace());
    at_.leave();
  }
  template <class Problem>
  void check(const Problem&) {}

  // What was being read: "body kind 0 (sbot) part 2's shows LEDs".
  std::string at() const { return field_ ? at_.of(field_) : at_.where(); }

 private:
  template <class T, class... Rest>
  static std::size_t smallest(const Rest&... rest) {
    if constexpr (kDescribed<Rest...>) {
      Smallest measure;
      T entry{};
      first(rest...)(measure, entry);
      return measure.bytes();
    } else {
      return Codec<T>::kSmallest;
    }
  }

  ByteReader& r_;
  Location at_;
  const char* field_ = nullptr;
};

// Stops at the first problem.
class Checker {
 public:
  const std::string& problem() const { return problem_; }

  template <class T, class... Rules>
  void field(const char* name, const T& v, const Rules&... rules) {
    if (problem_.empty()) value([&] { return at_.of(name); }, v, rules...);
  }
  template <class T, class... Rest>
  void list(const char* name, const char* noun, const std::vector<T>& v, const Rest&... rest) {
    if (!problem_.empty()) return;
    if (const std::size_t most = limit(rest...); v.size() > most)
      return fail(at_.where().empty() ? "more than " + std::to_string(most) + " " + name
                                      : at_.where() + " has more than " + std::to_string(most) +
                                            " " + name);
    for (std::size_t i = 0; i < v.size() && problem_.empty(); ++i) {
      at_.enter(noun, i);
      if constexpr (kDescribed<Rest...>)
        first(rest...)(*this, v[i]);
      else
        value([&] { return at_.where(); }, v[i], rest...);
      at_.leave();
    }
  }
  template <class T, class Describe>
  void optional(const char* name, const std::optional<T>& v, const Describe& describe) {
    if (!problem_.empty() || !v) return;
    at_.enterThe(name);
    describe(*this, *v);
    at_.leave();
  }
  template <class Problem>
  void check(const Problem& problem) {
    if (!problem_.empty()) return;
    if (const std::string p = problem(); !p.empty()) fail(within(p));
  }

 private:
  // `subject()` names the value: "the ceiling's height", "mesh 0 vertex 3".
  template <class Subject, class T, class... Rules>
  void value(const Subject& subject, const T& v, const Rules&... rules) {
    using C = CodecOf<T, Rules...>;
    if (!C::finite(v))
      return fail(subject() +
                  (C::kNumbers == 1 ? " is not finite" : " has a number that is not finite"));
    (keeps(subject, v, rules), ...);
  }

  template <class Subject, class T, class R>
  void keeps(const Subject& subject, const T& v, const R& rule) {
    if (!problem_.empty()) return;
    if constexpr (std::is_same_v<R, Positive>) {
      if (!(v > 0)) fail(subject() + " is not positive");
    } else if constexpr (std::is_same_v<R, NotNegative>) {
      if (v < 0) fail(subject() + " is negative");
    } else if constexpr (std::is_same_v<R, Ordered>) {
      if (v.min.x() > v.max.x() || v.min.y() > v.max.y())
        fail(subject() + " has its minimum above its maximum");
    } else if constexpr (std::is_same_v<R, Labels>) {
      at_.label(v);
    } else if constexpr (std::is_same_v<R, Known<T>>) {
      if (static_cast<long>(v) < 0 || v > rule.last)
        fail(subject() + " is unknown: " + std::to_string(static_cast<long>(v)));
    } else if constexpr (requires { rule.table->size(); }) {  // IndexInto
      const auto index = static_cast<std::int64_t>(v);
      const auto entries = static_cast<std::int64_t>(rule.table->size());
      if (rule.applies && (index < rule.first || index >= entries))
        fail(at_.where() + " " + rule.relation + " " + std::to_string(index) + " of " +
             std::to_string(entries));
    }
  }

  std::string within(const std::string& problem) const {
    const std::string at = at_.where();
    return at.empty() ? problem : at + " " + problem;
  }
  void fail(std::string problem) { problem_ = std::move(problem); }

  Location at_;
  std::string problem_;
};

template <class Record, class Describe>
void write(ByteWriter& w, const Record& record, const Describe& describe) {
  Writer writer(w);
  describe(writer, record);
}

// Errors name what was being read: "corrupt at byte 40: zone 1 (nest)'s
// colour: a length runs past the end of its section".
template <class Record, class Describe>
void read(ByteReader& r, Record& record, const Describe& describe) {
  Reader reader(r);
  try {
    describe(reader, record);
  } catch (Corrupt& e) {
    if (const std::string at = reader.at(); !at.empty()) e.what = at + ": " + e.what;
    throw;
  }
}

// The first rule `record` breaks, or "".
template <class Record, class Describe>
std::string problem(const Record& record, const Describe& describe) {
  Checker checker;
  describe(checker, record);
  return checker.problem();
}

}  // namespace swarmsim::recording::codec
