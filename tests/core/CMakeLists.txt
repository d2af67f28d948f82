pemo_add_gtest(test_core SOURCES test_core_errors.cpp test_core_log.cpp test_core_files.cpp
                          test_core_utf8.cpp test_core_result_stage.cpp
               LIBS pemo::core)
