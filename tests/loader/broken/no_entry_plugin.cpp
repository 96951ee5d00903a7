// A shared library that is not a Strata plugin: no entry symbol.
extern "C" __attribute__((visibility("default"))) int some_other_function() { return 42; }
