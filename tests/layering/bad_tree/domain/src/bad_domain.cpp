// Deliberately wrong: the domain reaches up into the runtime.
#include "strata/world.hpp"
#include "strata/runtime/session.hpp"
