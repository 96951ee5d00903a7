// Deliberately wrong: the CLI includes a plugin header.
#include <string>

#include "strata_fake/fake.hpp"
