#pragma once
// Named members. Each struct of the control API that crosses the line
// between a controller and its robot (readings, commands, the status) lists
// its members once more, right below them, with their names:
//
//   static constexpr auto fields() { return std::tuple{field("angle", &Self::angle), ...}; }
//
// so that the simulator's storage, silenced sensors, traces, the host
// program and the ABI check walk every reading and command from that one
// list. describesEveryMember<T>() checks at compile time that the list
// holds every member: a member added to the struct and not to its list
// fails to build.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

namespace swarmsim {

// One member of S: its name and where it is.
template <class S, class M>
struct Field {
  using Struct = S;
  using Member = M;
  std::string_view name;
  M S::*member;
};

template <class S, class M>
constexpr Field<S, M> field(std::string_view name, M S::*member) {
  return {name, member};
}

template <class T>
concept Described = requires { T::fields(); };

// Calls f(field) for every field of T, in order.
template <Described T, class F>
constexpr void forEachField(F&& f) {
  std::apply([&](const auto&... fields) { (f(fields), ...); }, T::fields());
}

template <Described T>
inline constexpr std::size_t kFieldCount = std::tuple_size_v<decltype(T::fields())>;

// The names of an enumeration's values, in order from 0: an overload
// enumeratorNames(E) next to each enumeration (found by argument-dependent
// lookup).
template <class E>
concept Named = std::is_enum_v<E> && requires(E e) { enumeratorNames(e); };

namespace detail {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// Converts to any member type. Not to an optional: std::optional<T> takes
// it through its converting constructor instead (both ways would be
// ambiguous).
struct AnyMember {
  template <class U>
    requires(!IsOptional<std::remove_cvref_t<U>>::value)
  operator U() const;
};

template <class T, std::size_t... I>
constexpr bool initialisableFrom(std::index_sequence<I...>) {
  return requires { T{(void(I), AnyMember{})...}; };
}

}  // namespace detail

// True when T's field list has as many entries as T has members: T{x1..xN}
// initialises it and T{x1..xN+1} does not.
template <Described T>
constexpr bool describesEveryMember() {
  constexpr std::size_t n = kFieldCount<T>;
  return detail::initialisableFrom<T>(std::make_index_sequence<n>()) &&
         !detail::initialisableFrom<T>(std::make_index_sequence<n + 1>());
}

}  // namespace swarmsim
