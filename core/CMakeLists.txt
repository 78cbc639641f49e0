add_library(meshfree_core
  node_set.cpp
  node_generators.cpp
  derivative_ops.cpp
  neighbour_search.cpp
  stencils.cpp
  gsph_weights.cpp
  kernel_engine_base.cpp
  sph_weights.cpp
  multiquadric_rbf.cpp
  rbf_fd_weights.cpp
  engine_registry.cpp
  operator_assembly.cpp
  boundary_conditions.cpp
  fields.cpp
  incompressible_flow.cpp
  pressure_projection.cpp
  steady_state_extrapolation.cpp
  periodic_operators.cpp
  rbf_interpolation.cpp
  time_integrator.cpp
  time_loop.cpp
  progress_display.cpp
)
target_include_directories(meshfree_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshfree_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE nanoflann::nanoflann)
