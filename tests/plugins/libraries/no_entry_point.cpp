// A shared library that is not a plugin: no SWARMSIM_PLUGIN.
extern "C" int not_a_plugin() { return 42; }
