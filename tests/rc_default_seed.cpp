// Linked into every test binary: a fixed default rapidcheck seed keeps CI
// reproducible, while RC_PARAMS given by the caller wins, e.g.
//   RC_PARAMS="seed=42 max_success=5000" ctest
// rapidcheck reads RC_PARAMS lazily, on the first property, after this runs.
#include <cstdlib>

namespace {
const bool kDefaultSeedSet = [] { return setenv("RC_PARAMS", "seed=20261213", 0) == 0; }();
}  // namespace
