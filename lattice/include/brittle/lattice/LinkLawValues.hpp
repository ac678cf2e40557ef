#pragma once
/// \file LinkLawValues.hpp
/// Any link law of AnyLinkLaw as a name and numbers, and back: what the LAMMPS export writes
/// on the brittle style's command lines and what brittle-lammps's styles read from them and
/// keep in their restart files (docs/scenes/lattice_lammps.md, "brittle-lammps").  Everything
/// here is generic over the alternatives of AnyLinkLaw and their kParameters, so a new law
/// needs nothing in this file, in the export or in the styles.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "brittle/lattice/LinkLaws.hpp"

namespace brittle::lattice {

/// A link law as its name (kName), its parameters (kParameters) and their values.
struct LinkLawValues {
    std::string name;
    std::vector<LawParameter> parameters;
    std::vector<double> values;  ///< one per parameter, in kParameters' order (a flag: 1 or 0)
};

namespace detail {
template <class L>
LinkLawValues values_of(const L& law) {
    const auto v = law.parameters();
    return {L::kName, std::vector<LawParameter>(L::kParameters.begin(), L::kParameters.end()),
            std::vector<double>(v.begin(), v.end())};
}
template <std::size_t... I>
std::optional<AnyLinkLaw> law_named(std::string_view name, const std::vector<double>& values, std::index_sequence<I...>) {
    std::optional<AnyLinkLaw> out;
    auto try_one = [&]<std::size_t J>(std::integral_constant<std::size_t, J>) {
        using L = std::variant_alternative_t<J, AnyLinkLaw>;
        if (out || name != L::kName) return;
        std::array<double, L::kParameters.size()> a{};
        if (values.size() != a.size()) return;
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = values[i];
        out = L::from_parameters(a);
    };
    (try_one(std::integral_constant<std::size_t, I>{}), ...);
    return out;
}
}  // namespace detail

/// The name, parameters and values of `law`.
inline LinkLawValues link_law_values(const AnyLinkLaw& law) {
    return std::visit([](const auto& l) { return detail::values_of(l); }, law);
}

/// The names, parameters and default values of every alternative of AnyLinkLaw, in order.
inline std::vector<LinkLawValues> link_law_defaults() {
    std::vector<LinkLawValues> out;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (out.push_back(detail::values_of(std::variant_alternative_t<I, AnyLinkLaw>{})), ...);
    }(std::make_index_sequence<std::variant_size_v<AnyLinkLaw>>{});
    return out;
}

/// The law named `v.name` made from `v.values`; nullopt if no alternative has that name or
/// the number of values is not its number of parameters.
inline std::optional<AnyLinkLaw> make_link_law(const LinkLawValues& v) {
    return detail::law_named(v.name, v.values, std::make_index_sequence<std::variant_size_v<AnyLinkLaw>>{});
}

}  // namespace brittle::lattice
