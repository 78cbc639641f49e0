add_library(meshfree_problems
  derivative_study.cpp
  error_norms.cpp
  distributed_profile.cpp
  method_label.cpp
  run_record.cpp
  line_profile.cpp
  heat_conduction.cpp
  burgers3d.cpp
  burgers1d_adaptive.cpp
  burgers2d_adaptive.cpp
  poiseuille.cpp
  reference_table.cpp
  corner_stokes_flow.cpp
  steady_solver.cpp
  cavity_domain.cpp
  cavity.cpp
  natconv_domain.cpp
  split_domain.cpp
  march_agreement.cpp
  natural_convection.cpp
)
target_include_directories(meshfree_problems PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshfree_problems PUBLIC meshfree_core meshfree_adapt meshfree_output)
target_compile_definitions(meshfree_problems PRIVATE MESHFREE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
