# Faults around the grounder model cache: where a relative model path lands (issue 11 item 2),
# and a model folder that cannot be written (read-only, full: issue 11 item 14).
strata_add_test(model_cache_fault_test SOURCES model_cache_fault_test.cpp
                PLUGINS grid amdp brtdp ibm2 LABELS faults)
add_dependencies(model_cache_fault_test strata_cli)
