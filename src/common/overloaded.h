#pragma once
// Lambdas as one visitor of a std::variant, one per alternative:
//   std::visit(Overloaded{[](const A&) {...}, [](const B&) {...}}, value);
namespace swarmsim {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace swarmsim
