include(PemoEigenAbi)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/pemo/core/version.hpp @ONLY)
pemo_record_eigen_abi(${CMAKE_CURRENT_BINARY_DIR}/include/pemo/core/eigen_abi.hpp)
pemo_add_module(core DEPS Threads::Threads PRIVATE_DEPS ${CMAKE_DL_LIBS})
target_include_directories(pemo_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pemo/core/version.hpp
              ${CMAKE_CURRENT_BINARY_DIR}/include/pemo/core/eigen_abi.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pemo/core)
