#pragma once
// A visitor from lambdas, for std::visit over io's variants (the key table's
// accessors, the scenario's values). Private to io.

namespace traj::io::detail {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;  // clang 14 (the fuzz build) deduces no aggregate

}  // namespace traj::io::detail
