// md: the pair list and the integrator's history as checkpoint sections.
#include "brittle/lattice/md/Checkpoint.hpp"

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/md/PairTerm.hpp"

namespace brittle::lattice::md {
namespace {
void put_box(ByteWriter& w, const Box& b) {
    for (double v : {b.ax, b.ay, b.bx, b.by}) w.f64(v);
    w.u8(b.periodic_a);
    w.u8(b.periodic_b);
}
Box get_box(ByteReader& r) {
    Box b;
    for (double* v : {&b.ax, &b.ay, &b.bx, &b.by}) *v = r.f64();
    b.periodic_a = r.u8() != 0;
    b.periodic_b = r.u8() != 0;
    return b;
}
}  // namespace

std::string encode_pair_list(const PairTerm& pair) {
    const VerletList::Reference ref = pair.list_reference();
    ByteWriter w;
    put_box(w, pair.box());
    w.u8(ref.built);
    w.i64(ref.rebuilds);
    w.vec(ref.x);
    w.vec(ref.y);
    put_box(w, ref.box);
    return std::move(w.bytes());
}

void restore_pair_list(PairTerm& pair, std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what + " [pairs]");
    const Box box = get_box(r);
    VerletList::Reference ref;
    ref.built = r.u8() != 0;
    ref.rebuilds = static_cast<int>(r.i64());
    ref.x = r.vec<double>();
    ref.y = r.vec<double>();
    ref.box = get_box(r);
    r.expect_done();
    if (ref.x.size() != ref.y.size() || (ref.built && ref.x.size() != pair.list().atoms()))
        throw CheckpointError(what + " [pairs]: the list's reference has another number of atoms");
    pair.set_box(box);
    pair.restore_list(ref);
}

std::string encode_integrator(const Engine& e) {
    const Integrator& integ = e.integrator();
    ByteWriter w;
    w.str(integ.name());
    integ.save(e.state(), w);
    return std::move(w.bytes());
}

void restore_integrator(Integrator& integ, std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what + " [integrator]");
    const std::string name = r.str();
    if (name != integ.name())
        throw CheckpointError(what + " [integrator]: written by the integrator '" + name + "', this run uses '" + integ.name() + "'");
    integ.load(r);
    r.expect_done();
}

}  // namespace brittle::lattice::md
