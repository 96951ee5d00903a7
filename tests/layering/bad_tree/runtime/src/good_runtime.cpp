// Fine: the runtime includes the domain and the SDK.
#include "strata/domain/cleanup_domain.hpp"
#include "strata/world.hpp"
