#pragma once
// Lambdas as one visitor of a std::variant, one per alternative:
//   std::visit(Overloaded{[](const A&) {...}, [](const B&) {...}}, value);
namespace swarmsim {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// C++20 deduces this for aggregates, but clang before 17 does not.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace swarmsim
