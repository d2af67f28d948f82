pemo_add_module(tasks
  DEPS pemo::core pemo::multibody pemo::spline pemo::solvers Eigen3::Eigen
       nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(pemo_tasks PRIVATE PEMO_BUILD_PLUGIN_DIR="${PEMO_BUILD_PLUGIN_DIR}"
                                              PEMO_INSTALL_PLUGIN_SUBDIR="${PEMO_INSTALL_PLUGIN_DIR}")
