// A shared library that is not a glint plugin.
extern "C" __attribute__((visibility("default"))) int some_other_library_function() { return 1; }
