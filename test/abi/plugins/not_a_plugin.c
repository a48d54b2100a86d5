/* A plain shared object with no pushbench entry symbol. */
__attribute__((visibility("default"))) int not_a_plugin_answer(void) { return 42; }
