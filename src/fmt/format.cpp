// fmt's implementation, compiled once for the whole project (the library traj_fmt).
//
// Every other file includes only fmt's declarations (<fmt/format.h> without
// FMT_HEADER_ONLY); the functions they call (vformat, vprint, the shortest
// round-trip double conversion, the error reporting) are defined here, from
// Debian's <fmt/format-inl.h>. Debian ships no static libfmt, and the static
// traj needs one: this file is it. Header-only mode compiled that
// implementation again in every file that included fmt (4-5 s each).
#include <fmt/format-inl.h>

#include <locale>

FMT_BEGIN_NAMESPACE
namespace detail {

// The templates <fmt/format.h> declares but does not define (format-inl.h
// defines them), instantiated for what the declarations promise: the
// Dragonbox shortest representation of float and double, the locale's
// separators for char and wchar_t, and the locale_ref conversions.
template FMT_API auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template FMT_API auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;

template FMT_API locale_ref::locale_ref(const std::locale& loc);
template FMT_API auto locale_ref::get<std::locale>() const -> std::locale;

template FMT_API auto thousands_sep_impl<char>(locale_ref) -> thousands_sep_result<char>;
template FMT_API auto thousands_sep_impl<wchar_t>(locale_ref) -> thousands_sep_result<wchar_t>;
template FMT_API auto decimal_point_impl(locale_ref) -> char;
template FMT_API auto decimal_point_impl(locale_ref) -> wchar_t;

}  // namespace detail
FMT_END_NAMESPACE
