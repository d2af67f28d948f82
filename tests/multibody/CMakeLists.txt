# Multibody suites. The dynamics tests need Orocos KDL as the independent reference.
set(_mb_support mb_random_model.cpp)
pemo_add_gtest(test_mb_kdl
  SOURCES test_mb_kdl.cpp test_mb_frame_kinematics.cpp mb_kdl_reference.cpp mb_shared_robots.cpp
          ${_mb_support}
  LIBS pemo::multibody ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)
target_include_directories(test_mb_kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS})

# URDF loader ("urdf" helper): urdfdom is linked for independent walks of the same files.
pemo_add_gtest(test_urdf
  SOURCES test_urdf_robots.cpp test_urdf_merge.cpp test_urdf_actuators.cpp test_urdf_invalid.cpp
          test_urdf_invariants.cpp
  LIBS pemo::multibody urdfdom::urdfdom_model)

pemo_add_gtest(test_mb_derivatives
  SOURCES test_mb_derivatives.cpp ${_mb_support}
  LIBS pemo::multibody)

pemo_add_gtest(test_mb_second_derivatives
  SOURCES test_mb_second_derivatives.cpp ${_mb_support}
  LIBS pemo::multibody)

pemo_add_gtest(test_mb_frame_second_derivatives
  SOURCES test_mb_frame_second_derivatives.cpp mb_shared_robots.cpp ${_mb_support}
  LIBS pemo::multibody urdfdom::urdfdom_model)

pemo_add_gtest(test_mb_identities
  SOURCES test_mb_identities.cpp ${_mb_support}
  LIBS pemo::multibody)

pemo_add_gtest(test_mb_kernel_paths
  SOURCES test_mb_kernel_paths.cpp ${_mb_support}
  LIBS pemo::multibody)

# The allocation counter defines malloc itself (forwarding to glibc), which takes allocations
# away from ASan while ASan's free() still gets the pointers: not under asan or fuzz.
if(NOT PEMO_SANITIZED)
  pemo_add_gtest(test_mb_allocation
    SOURCES test_mb_allocation.cpp ${_mb_support} ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
    LIBS pemo::multibody)
  target_include_directories(test_mb_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

# The recursions' inlined sin/cos is internal to the module: test it through its header.
pemo_add_gtest(test_mb_sincos SOURCES test_mb_sincos.cpp LIBS pemo::multibody)
target_include_directories(test_mb_sincos PRIVATE ${PROJECT_SOURCE_DIR}/multibody/src)

# The dynamics recursion has a portable and an AVX2 path (docs/multibody.md); Data takes the
# AVX2 one where the CPU has it. The reference suites run once more on the portable path.
foreach(_suite test_mb_kdl test_mb_identities test_mb_allocation test_mb_second_derivatives)
  if(TARGET ${_suite})
    gtest_discover_tests(${_suite} DISCOVERY_MODE PRE_TEST TEST_PREFIX "portable."
                         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                         PROPERTIES ENVIRONMENT "PEMO_KERNEL=portable")
  endif()
endforeach()

# URDF visual geometry on the model's bodies (for pemo's animation page).
pemo_add_gtest(test_urdf_visuals SOURCES test_urdf_visuals.cpp LIBS pemo::multibody)
