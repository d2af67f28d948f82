// A valid shared library that is not a cost plugin: it exports something, but not the entry.
extern "C" __attribute__((visibility("default"))) int pemo_test_not_an_entry(void) {
  return 1;
}
