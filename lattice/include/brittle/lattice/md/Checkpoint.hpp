#pragma once
/// \file md/Checkpoint.hpp
/// The md parts of a checkpoint (docs/scenes/lattice_checkpoint.md) as sections of a
/// run loop (run/StepLoop.hpp): the pair term's Verlet list and the integrator's history.  With
/// the engine's own section they make a resumed MD run continue bit for bit.
#include <string>
#include <string_view>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice::md {

class PairTerm;

/// The pair term's Verlet-list reference (VerletList::Reference) and cell as a checkpoint
/// section, and back: the restored list is the one the run had, pair for pair.
std::string encode_pair_list(const PairTerm& pair);
void restore_pair_list(PairTerm& pair, std::string_view bytes, const std::string& what);

/// The name and history (Integrator::save) of the integrator of `e` as a section, and back;
/// a section of another integrator, or a malformed one, is a CheckpointError.
std::string encode_integrator(const Engine& e);
void restore_integrator(Integrator& integ, std::string_view bytes, const std::string& what);

}  // namespace brittle::lattice::md
