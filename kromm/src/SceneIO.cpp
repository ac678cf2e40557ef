// The brittle-kromm scene (keys: docs/scenes/kromm.md).
#include "brittle/kromm/SceneIO.hpp"

#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/kromm/Schemes.hpp"

namespace brittle::kromm {

void describe(schema::Visitor& v, KrommScene& k) {
    v.choice("medium.formulation", k.medium.formulation, kFormulationChoices,
             "2-D reading (A3a / A3b): nu_e = nu/(1-nu) or nu_e = nu");
    v.number("medium.nu", k.medium.nu, Range::open(-1.0, 0.5), "1",
             "Poisson ratio (of the solid in plane strain, of the plate in plane stress)");
    v.numbers("radii.r_over_a", k.radii, Range::any(), "a", "radii where the fields are computed, each >= 1, at least one");
    v.number("time.t_end", k.solve.t_end, Range::positive(), "a/C_L",
             "last time, measured from the start of the wall motion (front reaches r at t = r/a - 1); "
             "t_end >= r/a - 1 + 4 steps for every radius");
    v.number("time.step", k.solve.step, Range::left_open(0.0, 1.0), "a/C_L",
             "time step h behind the front (above 1 the kernel moments would lose accuracy)");
    static const std::vector<std::string> kSchemes = scheme_names();
    v.string("solver.scheme", k.solve.scheme, kSchemes,
             "product-integration rule (orders 1, 1.5, 2, 3; the `naive_*` rules sample k pointwise and fail)");
    v.choice("solver.algorithm", k.solve.algorithm, kAlgorithmChoices,
             "forward substitution O(N^2), FFT-blocked O(N log^2 N), or direct up to 1024 steps and fast above");
    v.boolean("solver.allow_inconsistent", k.solve.allow_inconsistent,
              "admit the `naive_*` rules (they then warn on stderr and in the sidecar); without it they are refused "
              "with exit status 4");
    v.boolean("solver.estimate_error", k.solve.estimate_error,
              "also solve with step 2h; sidecar `error_estimate` = max over nodes, fields and radii of "
              "abs(w_h - w_2h)/(2^p - 1)");
    v.integer("output.every", k.every, {1, 1000000}, "", "write every n-th node (the last one always)");
}

KrommScene read_scene(Scene& scene) {
    KrommScene k;
    schema::read(scene, k);
    scene.finish();
    if (k.radii.empty()) throw scene.error("radii.r_over_a", "at least one radius r/a >= 1");
    for (double r : k.radii) {
        if (!(r >= 1.0)) {  // name the offending element (Scene prints a whole array over several lines)
            const ConfigError e = scene.error("radii.r_over_a", "every radius r/a >= 1 (the medium is outside the cavity)");
            throw ConfigError(e.file(), e.line(), e.key(), format_number(r), e.expected());
        }
    }
    for (double r : k.radii)
        if (k.solve.t_end < r - 1.0 + 4.0 * k.solve.step)
            throw scene.error("time.t_end", fmt::format("t_end >= r/a - 1 + 4 steps for every radius (r/a = {} "
                                                        "needs t_end >= {})",
                                                        r, r - 1.0 + 4.0 * k.solve.step));
    return k;
}

std::string keys_markdown() { return schema::markdown(KrommScene{}); }

}  // namespace brittle::kromm
