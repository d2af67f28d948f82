pemo_add_module(spline DEPS pemo::core Eigen3::Eigen)
