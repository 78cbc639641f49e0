# problems/common: what several case drivers share (the run record, error norms, profiles,
# reference tables, the steady solver's options, the split of a box among processes).
# problems/cases: one driver per case of SPEC §6, with its exact solution and domain.
add_library(meshfree_problem_common
  common/error_norms.cpp
  common/distributed_profile.cpp
  common/method_label.cpp
  common/run_record.cpp
  common/line_profile.cpp
  common/reference_table.cpp
  common/steady_solver.cpp
  common/split_domain.cpp
  common/march_agreement.cpp
  common/adaptive_march.cpp
  common/steady_march.cpp
  common/flow_domain.cpp
  common/flow_march.cpp
  common/shedding.cpp)
target_link_libraries(meshfree_problem_common PUBLIC meshfree_core meshfree_adapt meshfree_output)
target_compile_definitions(meshfree_problem_common PRIVATE MESHFREE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")

add_library(meshfree_problems
  cases/derivative_study.cpp
  cases/heat_conduction.cpp
  cases/burgers3d.cpp
  cases/burgers1d_adaptive.cpp
  cases/burgers2d_adaptive.cpp
  cases/poiseuille.cpp
  cases/corner_stokes_flow.cpp
  cases/cavity_domain.cpp
  cases/cavity.cpp
  cases/natconv_domain.cpp
  cases/natural_convection.cpp
  cases/node_generation.cpp
  cases/flow_steps.cpp
  cases/geometry_flow.cpp
  cases/geometry_flow_unsteady.cpp)
target_link_libraries(meshfree_problems PUBLIC meshfree_problem_common)
