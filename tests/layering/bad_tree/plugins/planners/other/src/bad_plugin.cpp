// Deliberately wrong: a plugin includes another plugin and the runtime.
#include "strata_fake/fake.hpp"
#include "strata/runtime/session.hpp"
