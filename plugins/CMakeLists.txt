# The paper's three costs, each its own loadable module: nothing links them, pemo finds them at
# run time like any user's plugin, so they prove the plugin path works.
pemo_add_cost_plugin(time_optimal SOURCES time_optimal/time_optimal.cpp)
pemo_add_cost_plugin(joint_load SOURCES joint_load/joint_load.cpp)
pemo_add_cost_plugin(vertical_torque SOURCES vertical_torque/vertical_torque.cpp)
# The link-kinematics example ships too, so that its example problem
# (examples/robots/ur5_tool_acceleration.yaml) runs as it is.
pemo_add_cost_plugin(tool_acceleration
                     SOURCES ${PROJECT_SOURCE_DIR}/examples/plugins/tool_acceleration/tool_acceleration.cpp)

# One name for "the bundled plugins are built", for tests and tools that load them.
add_custom_target(pemo_cost_plugins
  DEPENDS pemo_cost_time_optimal pemo_cost_joint_load pemo_cost_vertical_torque
          pemo_cost_tool_acceleration)
