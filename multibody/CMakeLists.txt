pemo_add_module(multibody
  DEPS pemo::core Eigen3::Eigen
  PRIVATE_DEPS urdfdom::urdfdom_model PkgConfig::TINYXML console_bridge::console_bridge)
