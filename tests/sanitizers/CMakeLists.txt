# Only in sanitized builds: proves that a sanitizer report ends the test process with a failure
# (-fno-sanitize-recover, the asan test preset's ASAN_OPTIONS/UBSAN_OPTIONS) instead of a line
# on stderr that ctest would never look at.
if(PEMO_SANITIZED)
  pemo_add_gtest(test_sanitizers_fatal SOURCES test_sanitizers_fatal.cpp)
endif()
