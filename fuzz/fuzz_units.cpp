// io::parse_quantity on arbitrary text. The first byte picks the dimension
// and the unit system (so libFuzzer learns which matter); the rest is the
// text. Expected: a finite SI value, or io::InputError naming the path.
// Anything else (another exception, a sanitizer report) is a bug and crashes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.hpp"
#include "traj/io/error.hpp"
#include "traj/io/units.hpp"

using traj::io::Dim;
using traj::io::UnitSystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr int kDims = static_cast<int>(Dim::areal_density) + 1;  // every dimension
  const Dim dim = static_cast<Dim>(data[0] % kDims);
  const UnitSystem u = (data[0] / kDims) % 2 ? UnitSystem::english : UnitSystem::si;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const double v = traj::io::parse_quantity(text, dim, u, "fuzz.value");
    traj::fuzz::check(std::isfinite(v), "parse_quantity returned a non-finite value", text);
  } catch (const traj::io::InputError& e) {
    const std::string_view msg = e.what();
    traj::fuzz::check(msg.rfind("fuzz.value: ", 0) == 0, "error does not name the path", msg);
  }
  return 0;
}
