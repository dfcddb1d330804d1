// A plugin built against a future plugin ABI: the loader must refuse it before registering.
extern "C" __attribute__((visibility("default"))) int glint_plugin_abi_version() { return 999; }
extern "C" __attribute__((visibility("default"))) void glint_register_plugin(void*) {
  __builtin_trap();  // never called
}
