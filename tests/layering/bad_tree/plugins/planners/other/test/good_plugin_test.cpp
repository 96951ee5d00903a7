// Fine: a plugin test may use the runtime.
#include "strata/runtime/session.hpp"
