# strata_domain: the Cleanup World (state, goals, hierarchy, level MDPs, geometry, map checks) and
# the binder. Needs only the SDK; bodies and planners that model Cleanup link it by name.
strata_add_library(strata_domain EXPORT_NAME domain PUBLIC strata_sdk)
