// Must NOT compile: a choice table that misses an enumerator (ctest
// common.schema.incomplete_choice_table_is_rejected expects the compiler to fail).
// With -DCOMPLETE it names every enumerator and compiles (the same test's control).
#include "brittle/common/Schema.hpp"

enum class Law { linear, cubic, quintic, count };
#ifdef COMPLETE
constexpr auto kLaw = brittle::schema::choices<Law>({{"linear", Law::linear}, {"cubic", Law::cubic}, {"quintic", Law::quintic}});
#elif defined(DUPLICATE)
constexpr auto kLaw = brittle::schema::choices<Law>({{"linear", Law::linear}, {"cubic", Law::cubic}, {"cubic2", Law::cubic}});
#else
constexpr auto kLaw = brittle::schema::choices<Law>({{"linear", Law::linear}, {"cubic", Law::cubic}});
#endif
int main() { return static_cast<int>(kLaw.size()); }
